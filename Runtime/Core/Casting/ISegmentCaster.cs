namespace Touchdown
{
    /// <summary>
    /// Sweeps a probe (a point, or a shape chosen when the caster is built) along a segment against some world.
    /// The solver takes it through a generic constraint (<c>where TCaster : ISegmentCaster</c>) and by <c>ref</c>,
    /// so struct casters are neither boxed nor copied. Implementations must not allocate or throw per call. A caster of
    /// moving surfaces sets <see cref="CastHit.SurfaceVelocity"/> on its exact hits (and usually implements
    /// <see cref="ISurfaceMotion"/> for contact sequences).
    /// </summary>
    public interface ISegmentCaster
    {
        /// <summary>
        /// False when this caster cannot sweep its probe shape; the solver then returns
        /// <see cref="LandingStatus.UnsupportedProbe"/> without casting, instead of a wrong answer.
        /// </summary>
        bool SupportsProbe { get; }

        /// <summary>Sweeps the probe along <paramref name="query"/> (see <see cref="SweepQuery"/> for exact vs conservative rules).</summary>
        /// <param name="query">The segment, inflation and mode.</param>
        /// <param name="hit">The earliest qualifying hit; undefined when the method returns false.</param>
        /// <returns>True when something qualifying was hit.</returns>
        bool Cast(in SweepQuery query, out CastHit hit);
    }
}
