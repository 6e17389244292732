using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>The flying body of a scenario: its launch state and the probe shape it sweeps.</summary>
    internal sealed class BodySpec
    {
        /// <summary>Centre at launch (world units).</summary>
        public Vector2 Position;

        /// <summary>Velocity at launch (world units per second); zero when the file gives none (<see cref="HasVelocity"/>).</summary>
        public Vector2 Velocity;

        /// <summary>False when the file left <c>velocity</c> out (allowed for <c>plan</c>, which finds one).</summary>
        public bool HasVelocity;

        /// <summary>The body's friction and bounciness (Unity's default material unless given).</summary>
        public SurfaceMaterial Material = SurfaceMaterial.Default;

        /// <summary>Multiplier on the scenario's gravity.</summary>
        public float GravityScale;

        /// <summary>Linear damping, per second.</summary>
        public float LinearDamping;

        /// <summary>The collision detection mode the fixed-step model predicts.</summary>
        public CollisionDetection CollisionDetection;

        public ProbeShape Shape = ProbeShape.Point;
    }
}
