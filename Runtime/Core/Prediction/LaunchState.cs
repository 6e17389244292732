using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The state of a body at the instant a prediction starts: where it is, how fast it moves and what pulls on it.
    /// All values are world units and seconds; the Unity layer fills it from a Rigidbody2D
    /// (centre of mass, linear velocity, <c>Physics2D.gravity</c>, <c>gravityScale</c>, linear damping).
    /// </summary>
    public readonly struct LaunchState
    {
        /// <summary>Where the body's centre of mass starts (world units): the point the path follows and every result reports as <see cref="LandingResult.CenterOfMass"/>. For a Rigidbody2D, its <c>worldCenterOfMass</c>.</summary>
        public readonly Vector2 Position;

        /// <summary>Linear velocity (world units per second).</summary>
        public readonly Vector2 Velocity;

        /// <summary>World gravity (world units per second²), e.g. <c>Physics2D.gravity</c>. May point anywhere or be zero.</summary>
        public readonly Vector2 Gravity;

        /// <summary>Multiplier on <see cref="Gravity"/> (Rigidbody2D.gravityScale). Any finite value, including 0 and negatives.</summary>
        public readonly float GravityScale;

        /// <summary>Linear damping (Rigidbody2D.linearDamping / drag), per second, ≥ 0. Used by the fixed-step model only.</summary>
        public readonly float LinearDamping;

        /// <summary>Creates a launch state.</summary>
        /// <param name="position">Probe centre (world units).</param>
        /// <param name="velocity">Linear velocity (world units per second).</param>
        /// <param name="gravity">World gravity (world units per second²).</param>
        /// <param name="gravityScale">Multiplier on gravity; 1 reproduces plain gravity.</param>
        /// <param name="linearDamping">Linear damping per second, ≥ 0; 0 means none.</param>
        public LaunchState(Vector2 position, Vector2 velocity, Vector2 gravity, float gravityScale = 1f, float linearDamping = 0f)
        {
            Position = position;
            Velocity = velocity;
            Gravity = gravity;
            GravityScale = gravityScale;
            LinearDamping = linearDamping;
        }

        /// <summary>Gravity actually applied to the body: <see cref="Gravity"/> × <see cref="GravityScale"/>.</summary>
        public Vector2 EffectiveGravity => Gravity * GravityScale;

        /// <summary>
        /// True when every value is finite, the position within 10⁷ world units, the velocity within 10⁶ world units per second,
        /// the effective gravity within 10⁶ world units per second², and the damping in [0, 10⁶]. A prediction from an invalid
        /// state returns <see cref="LandingStatus.InvalidLaunch"/> without casting.
        /// </summary>
        public bool IsValid =>
            FiniteMath.IsWithin(Position, PredictionLimits.MaxCoordinate)
            && FiniteMath.IsWithin(Velocity, PredictionLimits.MaxSpeed)
            && FiniteMath.IsWithin(EffectiveGravity, PredictionLimits.MaxAcceleration)
            && FiniteMath.IsFinite(GravityScale)
            && FiniteMath.IsFinite(LinearDamping) && LinearDamping >= 0f && LinearDamping <= PredictionLimits.MaxLinearDamping;
    }
}
