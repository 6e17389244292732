namespace Touchdown.Benchmarks
{
    /// <summary>One flight of the ghost benchmark: a circle body of <see cref="Radius"/> launched at <see cref="Launch"/>.</summary>
    public readonly struct GhostFlight
    {
        /// <summary>Creates a flight.</summary>
        /// <param name="launch">Position, velocity and gravity at the launch.</param>
        /// <param name="radius">Circle radius (world units).</param>
        public GhostFlight(LaunchState launch, float radius)
        {
            Launch = launch;
            Radius = radius;
        }

        /// <summary>Position, velocity and gravity at the launch.</summary>
        public LaunchState Launch { get; }

        /// <summary>Circle radius (world units).</summary>
        public float Radius { get; }
    }
}
