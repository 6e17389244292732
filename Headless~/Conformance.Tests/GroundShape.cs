using System.Numerics;

namespace Touchdown.Conformance
{
    /// <summary>One static shape in Box2D's terms: polygon and edge vertices are the cores (skin 0.01 around), a circle its full radius.</summary>
    public sealed class GroundShape
    {
        /// <summary>What it is.</summary>
        public GroundKind Kind;
        /// <summary>Chain points (a one-sided chain faces the left of this order), polygon vertices, or a box's centre.</summary>
        public Vector2[] Points;
        /// <summary>Box full size.</summary>
        public Vector2 Size;
        /// <summary>Box angle (degrees).</summary>
        public float AngleDegrees;
        /// <summary>Circle centre.</summary>
        public Vector2 Center;
        /// <summary>Circle radius in Box2D.</summary>
        public float Radius;
    }
}
