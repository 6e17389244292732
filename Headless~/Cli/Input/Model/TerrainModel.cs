using System.Numerics;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>One element of a scenario's <c>terrain</c> as written: its <c>type</c> says which of the other fields it takes.</summary>
    internal sealed class TerrainModel
    {
        /// <summary>edge-chain, box, circle or polygon.</summary>
        [JsonRequired] public string Type { get; set; }

        /// <summary>Edge-chain or polygon vertices (world units).</summary>
        public Vector2[] Points { get; set; }

        /// <summary>Edge chain: solid from both sides (true) or only from the left of its direction of travel.</summary>
        public bool? TwoSided { get; set; }

        /// <summary>Box or circle centre (world units).</summary>
        public Vector2? Center { get; set; }

        /// <summary>Box width and height (world units).</summary>
        public Vector2? Size { get; set; }

        /// <summary>Box rotation, degrees counter-clockwise.</summary>
        public float? Angle { get; set; }

        /// <summary>Circle radius (world units).</summary>
        public float? Radius { get; set; }

        /// <summary>The surface's bounciness (PhysicsMaterial2D.bounciness); Unity's default material when null.</summary>
        public float? Restitution { get; set; }

        /// <summary>The surface's friction coefficient (PhysicsMaterial2D.friction); Unity's default material when null.</summary>
        public float? Friction { get; set; }

        /// <summary>Linear velocity of a moving shape (world units per second); static when null.</summary>
        public Vector2? Velocity { get; set; }

        /// <summary>Angular velocity of a moving shape about its centre (degrees per second, counter-clockwise); 0 when null.</summary>
        public float? AngularVelocity { get; set; }
    }
}
