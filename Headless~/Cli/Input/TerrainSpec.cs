using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>One validated terrain shape. Only the fields of its <see cref="Kind"/> are set.</summary>
    internal sealed class TerrainSpec
    {
        public TerrainKind Kind;

        /// <summary>JSON path of the shape, for messages (e.g. <c>scenarios[0].terrain[2]</c>).</summary>
        public string Path;

        /// <summary>Edge-chain vertices in file order; polygon vertices counter-clockwise.</summary>
        public Vector2[] Points;

        /// <summary>Edge chain only: solid from both sides (true) or only from the left of its direction of travel.</summary>
        public bool TwoSided = true;

        public Vector2 Center;

        /// <summary>Box width and height (world units).</summary>
        public Vector2 Size;

        /// <summary>Box rotation, degrees counter-clockwise.</summary>
        public float Angle;

        public float Radius;

        /// <summary>The surface's friction and bounciness (Unity's default material unless given).</summary>
        public SurfaceMaterial Material = SurfaceMaterial.Default;

        /// <summary>Linear velocity (world units per second); zero for static terrain.</summary>
        public Vector2 Velocity;

        /// <summary>Angular velocity about <see cref="Pivot"/> (degrees per second, counter-clockwise).</summary>
        public float AngularVelocity;

        /// <summary>The shape's centre at the start, which it turns about: a box's or circle's centre, the middle of a chain's or polygon's bounds.</summary>
        public Vector2 Pivot;

        /// <summary>True when the shape moves during the flight.</summary>
        public bool Moves => Velocity != Vector2.Zero || AngularVelocity != 0f;

        /// <summary>The JSON <c>type</c> name of <see cref="Kind"/>.</summary>
        public static string TypeName(TerrainKind kind)
        {
            switch (kind)
            {
                case TerrainKind.EdgeChain: return "edge-chain";
                case TerrainKind.Box: return "box";
                case TerrainKind.Circle: return "circle";
                default: return "polygon";
            }
        }
    }
}
