using System.Numerics;

namespace Touchdown.Box2D
{
    /// <summary>A fixture to create: its shape in body space and its material, filter and user id.</summary>
    public struct B2ShapeDef
    {
        /// <summary>Box2D's polygon skin, <c>b2_polygonRadius</c> = 2 × <c>b2_linearSlop</c>.</summary>
        public const float PolygonRadius = 0.01f;

        /// <summary>The shape type.</summary>
        public B2ShapeKind Kind;
        /// <summary>Vertices in body space (polygon, edge: 2, chain).</summary>
        public Vector2[] Vertices;
        /// <summary>Circle radius, or the polygon skin (default <see cref="PolygonRadius"/>).</summary>
        public float Radius;
        /// <summary>Circle centre in body space.</summary>
        public Vector2 Center;
        /// <summary>Edge: one-sided with <see cref="Ghost0"/>/<see cref="Ghost3"/>; open chain: use them as its prev/next ghost vertices (otherwise extrapolated).</summary>
        public bool OneSided;
        /// <summary>Ghost vertex before the first (edge or open chain).</summary>
        public Vector2 Ghost0;
        /// <summary>Ghost vertex after the last (edge or open chain).</summary>
        public Vector2 Ghost3;
        /// <summary>Density (kg/m²). Default 1.</summary>
        public float Density;
        /// <summary>Friction coefficient. Default 0.4 (Unity's default material).</summary>
        public float Friction;
        /// <summary>Restitution. Default 0.</summary>
        public float Restitution;
        /// <summary>Restitution velocity threshold (m/s). Default 1.</summary>
        public float RestitutionThreshold;
        /// <summary>A sensor reports contacts but never collides.</summary>
        public bool IsSensor;
        /// <summary>Collision category bits. Default 1.</summary>
        public ushort CategoryBits;
        /// <summary>Collision mask bits. Default 0xFFFF.</summary>
        public ushort MaskBits;
        /// <summary>Collision group index. Default 0.</summary>
        public short GroupIndex;
        /// <summary>The caller's id, reported in contact events and queries.</summary>
        public long UserId;

        static B2ShapeDef Make(B2ShapeKind kind, Vector2[] vertices, float radius) => new B2ShapeDef
        {
            Kind = kind, Vertices = vertices, Radius = radius, Density = 1f, Friction = 0.4f,
            RestitutionThreshold = 1f, CategoryBits = 1, MaskBits = 0xFFFF,
        };

        /// <summary>A circle of <paramref name="radius"/> at <paramref name="center"/>.</summary>
        public static B2ShapeDef Circle(Vector2 center, float radius)
        {
            var def = Make(B2ShapeKind.Circle, null, radius);
            def.Center = center;
            return def;
        }

        /// <summary>A convex polygon with skin <paramref name="skin"/> (Box2D's own 0.01 by default).</summary>
        public static B2ShapeDef Polygon(Vector2[] vertices, float skin = PolygonRadius) => Make(B2ShapeKind.Polygon, vertices, skin);

        /// <summary>A box of half extents <paramref name="halfSize"/> centred at <paramref name="center"/>, rotated by <paramref name="angle"/> radians (as <c>b2PolygonShape::SetAsBox</c>).</summary>
        public static B2ShapeDef Box(Vector2 halfSize, Vector2 center = default, float angle = 0f, float skin = PolygonRadius)
        {
            float c = System.MathF.Cos(angle), s = System.MathF.Sin(angle);
            Vector2 P(float x, float y) => center + new Vector2(c * x - s * y, s * x + c * y);
            return Polygon(new[] { P(-halfSize.X, -halfSize.Y), P(halfSize.X, -halfSize.Y), P(halfSize.X, halfSize.Y), P(-halfSize.X, halfSize.Y) }, skin);
        }

        /// <summary>A two-sided edge.</summary>
        public static B2ShapeDef Edge(Vector2 a, Vector2 b) => Make(B2ShapeKind.Edge, new[] { a, b }, PolygonRadius);

        /// <summary>An open chain (one-sided in Box2D 2.4.1: solid on the right of the vertex order).</summary>
        public static B2ShapeDef Chain(Vector2[] vertices) => Make(B2ShapeKind.Chain, vertices, PolygonRadius);

        /// <summary>A closed chain.</summary>
        public static B2ShapeDef Loop(Vector2[] vertices) => Make(B2ShapeKind.ChainLoop, vertices, PolygonRadius);
    }
}
