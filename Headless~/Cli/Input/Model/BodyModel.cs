using System.Numerics;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>A scenario's <c>body</c> as written: launch state, gravity scale, damping, collision detection and probe shape.</summary>
    internal sealed class BodyModel
    {
        /// <summary>Centre at launch (world units).</summary>
        [JsonRequired] public Vector2 Position { get; set; }

        /// <summary>Velocity at launch (world units per second); <c>predict</c> and <c>draw</c> need it, <c>plan</c> ignores it.</summary>
        public Vector2? Velocity { get; set; }

        public float? GravityScale { get; set; }

        /// <summary>Linear damping, per second.</summary>
        public float? LinearDamping { get; set; }

        /// <summary>Unity's <c>Rigidbody2D.collisionDetectionMode</c>; continuous when null.</summary>
        public CollisionDetection? CollisionDetection { get; set; }

        /// <summary>The body's bounciness (PhysicsMaterial2D.bounciness); Unity's default material when null.</summary>
        public float? Restitution { get; set; }

        /// <summary>The body's friction coefficient (PhysicsMaterial2D.friction); Unity's default material when null.</summary>
        public float? Friction { get; set; }

        [JsonRequired] public ShapeModel Shape { get; set; }
    }
}
