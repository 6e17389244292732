using System;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Conformance
{
    /// <summary>
    /// How each Box2D shape is described to the core so that both see the same contact and TOI distances.
    /// <para>
    /// Box2D decides contacts on core distances: a manifold has points once the cores are closer than the sum of the two
    /// shapes' radii R (polygons and edges: the skin <c>b2_polygonRadius</c> 0.01; circles: their radius), and
    /// <c>b2TimeOfImpact</c> stops at max(linearSlop, R − 3·linearSlop). Only sums of radii enter, so a Box2D shape of
    /// radius ρ ≥ 0.01 is the same, for both rules, as the geometry of radius ρ − 0.01 with a 0.01 skin. Every body and
    /// surface is described that way: polygons and edges by their own vertices, circles with their radius less 0.01, and
    /// the core's contact skin is the sum of the two skins, <see cref="ContactOffset"/> = 0.02 for every pair (so
    /// R − 3·slop ≥ slop and the TOI target is the core's max(slop, skin − 3·slop) = 0.005 exactly).
    /// </para>
    /// A point body is a Box2D circle of radius 0.01: a point with a polygon's skin, the smallest round body whose rules
    /// the pair formula covers exactly. A capsule is two circles and the box between their centres whose core is 0.01
    /// narrower on each side (skin 0.01): the union has the capsule's contact and TOI distances everywhere.
    /// </summary>
    public static class BodyMapping
    {
        /// <summary>Box2D's polygon skin.</summary>
        public const float Skin = B2ShapeDef.PolygonRadius;

        /// <summary>The core's contact skin for every pair: body skin + surface skin.</summary>
        public const float ContactOffset = 2f * Skin;

        /// <summary>Box2D radius of the point body.</summary>
        public const float PointRadius = Skin;

        /// <summary>The probe the core sweeps for the scene's body.</summary>
        public static ProbeShape Probe(Scene s) => s.Body switch
        {
            BodyKind.Point => ProbeShape.Point,
            BodyKind.Circle => ProbeShape.Circle(s.Radius - Skin),
            BodyKind.Capsule => ProbeShape.Capsule(new Vector2(2f * (s.Radius - Skin), s.Height - 2f * Skin)),
            _ => ProbeShape.Box(new Vector2(s.Width, s.Height)),
        };

        /// <summary>The body's fixtures, in body space (centred on the origin, which is the centre of mass).</summary>
        public static B2ShapeDef[] BodyFixtures(Scene s)
        {
            switch (s.Body)
            {
                case BodyKind.Point:
                    return new[] { B2ShapeDef.Circle(Vector2.Zero, PointRadius) };
                case BodyKind.Circle:
                    return new[] { B2ShapeDef.Circle(Vector2.Zero, s.Radius) };
                case BodyKind.Capsule:
                    float a = 0.5f * s.Height - s.Radius;
                    return new[]
                    {
                        B2ShapeDef.Circle(new Vector2(0f, a), s.Radius),
                        B2ShapeDef.Circle(new Vector2(0f, -a), s.Radius),
                        B2ShapeDef.Box(new Vector2(s.Radius - Skin, a)),
                    };
                default:
                    return new[] { B2ShapeDef.Box(new Vector2(0.5f * s.Width, 0.5f * s.Height)) };
            }
        }

        /// <summary>Adds the scene's shapes to a reference world in order, so surface ids are shape index + 1.</summary>
        public static ReferenceWorld World(Scene s)
        {
            var world = new ReferenceWorld();
            foreach (GroundShape g in s.Shapes)
            {
                int id = g.Kind switch
                {
                    GroundKind.TwoSidedChain => world.AddEdgeChain(g.Points, true),
                    GroundKind.OneSidedChain => world.AddEdgeChain(g.Points, false),
                    GroundKind.Box => world.AddBox(g.Center, g.Size, g.AngleDegrees),
                    GroundKind.Circle => world.AddCircle(g.Center, g.Radius - Skin),
                    _ => world.AddPolygon(g.Points),
                };
                if (id != s.Shapes.IndexOf(g) + 1) throw new InvalidOperationException("surface ids out of order");
            }
            world.BuildIndex();
            return world;
        }

        /// <summary>
        /// The fixtures of one static shape (user id = surface id). A two-sided chain is one two-sided edge per segment;
        /// a one-sided chain is a Box2D chain in reverse order (Box2D 2.4.1 chains collide on the right of their order).
        /// </summary>
        public static B2ShapeDef[] GroundFixtures(GroundShape g)
        {
            switch (g.Kind)
            {
                case GroundKind.TwoSidedChain:
                    var edges = new B2ShapeDef[g.Points.Length - 1];
                    for (int i = 0; i < edges.Length; i++) edges[i] = B2ShapeDef.Edge(g.Points[i], g.Points[i + 1]);
                    return edges;
                case GroundKind.OneSidedChain:
                    var reversed = (Vector2[])g.Points.Clone();
                    Array.Reverse(reversed);
                    return new[] { B2ShapeDef.Chain(reversed) };
                case GroundKind.Box:
                    return new[] { B2ShapeDef.Box(0.5f * g.Size, g.Center, g.AngleDegrees * MathF.PI / 180f) };
                case GroundKind.Circle:
                    return new[] { B2ShapeDef.Circle(g.Center, g.Radius) };
                default:
                    return new[] { B2ShapeDef.Polygon(g.Points) };
            }
        }
    }
}
