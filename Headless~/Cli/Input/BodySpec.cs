using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>The flying body of a scenario: its launch state and the probe shape it sweeps.</summary>
    internal sealed class BodySpec
    {
        /// <summary>Centre at launch (world units).</summary>
        public Vector2 Position;

        /// <summary>Velocity at launch (world units per second).</summary>
        public Vector2 Velocity;

        /// <summary>Multiplier on the scenario's gravity.</summary>
        public float GravityScale;

        /// <summary>Linear damping, per second.</summary>
        public float LinearDamping;

        /// <summary>The collision detection mode the fixed-step model predicts.</summary>
        public CollisionDetection CollisionDetection;

        public ProbeShape Shape = ProbeShape.Point;
    }
}
