using System;
using System.Collections.Generic;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// A level-sized Box2D 2.4.1 world for the ghost benchmark: hilly ground of separate two-sided edges, floating platforms
    /// (rotated boxes) and convex rocks, all static fixtures on one static body at the origin. Every fixture has one child,
    /// and its user id is its table index + 1 (the surface id a <see cref="Box2DCaster"/> reports). The table keeps each
    /// fixture's core <c>b2DistanceProxy</c> (without Box2D's skin of 0.01), read once from Box2D, for the reference world.
    /// </summary>
    public sealed class Box2DLevel : IDisposable
    {
        /// <summary>Ground edges (each 0.75 m wide).</summary>
        public const int GroundEdges = 400;

        /// <summary>Floating platforms.</summary>
        public const int Platforms = 200;

        /// <summary>Rocks on the ground (convex hexagons).</summary>
        public const int Rocks = 40;

        /// <summary>Left end of the ground (world units); it spans 300 m.</summary>
        public const float Left = -150f;

        readonly Dictionary<IntPtr, int> m_Index = new Dictionary<IntPtr, int>();
        readonly List<Native.Proxy> m_CoreList = new List<Native.Proxy>();
        readonly Native.Proxy[] m_Core;
        readonly Vector2[] m_BoxMin, m_BoxMax; // each fixture core's box, in table order
        readonly int[] m_ByMinX; // table indices sorted by the boxes' min x
        readonly float m_MaxWidth; // the widest box

        /// <summary>Builds the level from a fixed seed.</summary>
        public Box2DLevel()
        {
            World = new B2World(Workloads.Gravity);
            World.SetAllowSleeping(false);
            B2Body ground = World.CreateBody(B2BodyType.Static, Vector2.Zero);
            float step = -2f * Left / GroundEdges;
            for (int i = 0; i < GroundEdges; i++)
            {
                float x0 = Left + i * step, x1 = x0 + step;
                Add(ground, B2ShapeDef.Edge(new Vector2(x0, GroundHeight(x0)), new Vector2(x1, GroundHeight(x1))));
            }

            var rng = new SplitMix(0x6057UL);
            for (int i = 0; i < Platforms; i++)
            {
                float x = (float)rng.Range(Left + 10, -Left - 10);
                var half = new Vector2((float)rng.Range(0.5, 3.0), (float)rng.Range(0.1, 0.5));
                var centre = new Vector2(x, GroundHeight(x) + (float)rng.Range(2.5, 12.0));
                Add(ground, B2ShapeDef.Box(half, centre, (float)rng.Range(-0.35, 0.35)));
            }

            var hexagon = new Vector2[6];
            for (int i = 0; i < Rocks; i++)
            {
                float x = (float)rng.Range(Left + 10, -Left - 10), r = (float)rng.Range(0.3, 0.9);
                for (int k = 0; k < 6; k++)
                {
                    double a = k * Math.PI / 3.0 + 0.2;
                    hexagon[k] = new Vector2(x + r * (float)Math.Cos(a), GroundHeight(x) + 0.6f * r * (float)Math.Sin(a));
                }
                Add(ground, B2ShapeDef.Polygon(hexagon));
            }

            m_Core = m_CoreList.ToArray();
            m_BoxMin = new Vector2[m_Core.Length];
            m_BoxMax = new Vector2[m_Core.Length];
            m_ByMinX = new int[m_Core.Length];
            for (int i = 0; i < m_Core.Length; i++)
            {
                CoreBox(m_Core[i], out m_BoxMin[i], out m_BoxMax[i]);
                m_ByMinX[i] = i;
                m_MaxWidth = MathF.Max(m_MaxWidth, m_BoxMax[i].X - m_BoxMin[i].X);
            }
            Array.Sort(m_ByMinX, (l, r) => m_BoxMin[l].X.CompareTo(m_BoxMin[r].X));
        }

        /// <summary>
        /// The table indices of the fixtures whose core's box overlaps <paramref name="lower"/>–<paramref name="upper"/>, from
        /// the level's own table of boxes (sorted by min x), without a call into Box2D: the same candidates as
        /// <c>QueryAabb</c> for a static level, cheaper where a caster asks often and finds little.
        /// </summary>
        /// <param name="lower">Lower corner (world units).</param>
        /// <param name="upper">Upper corner (world units).</param>
        /// <param name="indices">Receives the indices; the count is capped at its length.</param>
        /// <returns>How many were written.</returns>
        public int Overlapping(Vector2 lower, Vector2 upper, Span<int> indices)
        {
            float key = lower.X - m_MaxWidth;
            int lo = 0, hi = m_ByMinX.Length;
            while (lo < hi)
            {
                int mid = (lo + hi) >> 1;
                if (m_BoxMin[m_ByMinX[mid]].X < key)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            int count = 0;
            for (int k = lo; k < m_ByMinX.Length && count < indices.Length; k++)
            {
                int i = m_ByMinX[k];
                if (m_BoxMin[i].X > upper.X)
                    break;
                if (m_BoxMax[i].X >= lower.X && m_BoxMin[i].Y <= upper.Y && m_BoxMax[i].Y >= lower.Y)
                    indices[count++] = i;
            }
            return count;
        }

        static unsafe void CoreBox(in Native.Proxy core, out Vector2 min, out Vector2 max)
        {
            min = new Vector2(float.PositiveInfinity);
            max = new Vector2(float.NegativeInfinity);
            for (int k = 0; k < core.Count; k++)
            {
                var v = new Vector2(core.V[2 * k], core.V[2 * k + 1]);
                min = Vector2.Min(min, v);
                max = Vector2.Max(max, v);
            }
        }

        /// <summary>The Box2D world (static fixtures only, between ghost flights).</summary>
        public B2World World { get; }

        /// <summary>How many static fixtures the level has.</summary>
        public int FixtureCount => m_Core.Length;

        /// <summary>Ground height at <paramref name="x"/> (world units): a sum of two sines, vertices joined by straight edges.</summary>
        /// <param name="x">Horizontal position (world units).</param>
        /// <returns>The height of the hill curve there.</returns>
        public static float GroundHeight(float x) => 2f * MathF.Sin(x / 13f) + 0.8f * MathF.Sin(x / 4.1f);

        /// <summary>The fixture's index in this table (its surface id − 1), or −1 for a fixture of another body.</summary>
        /// <param name="fixture">A fixture handle from a query.</param>
        /// <returns>The index.</returns>
        public int IndexOf(IntPtr fixture) => m_Index.TryGetValue(fixture, out int i) ? i : -1;

        /// <summary>The fixture's core: the same vertices with radius 0.</summary>
        /// <param name="index">Table index.</param>
        /// <returns>The proxy.</returns>
        public ref readonly Native.Proxy Core(int index) => ref m_Core[index];

        /// <summary>
        /// The same geometry as a <see cref="ReferenceWorld"/>: every fixture's core (an edge as a two-sided 2-point chain, a
        /// polygon by its vertices), surface ids in table order, so it names fixtures as <see cref="Box2DCaster"/> does.
        /// </summary>
        /// <returns>A new world, index built.</returns>
        public unsafe ReferenceWorld ToReferenceWorld()
        {
            var world = new ReferenceWorld();
            Span<Vector2> points = stackalloc Vector2[8];
            for (int i = 0; i < m_Core.Length; i++)
            {
                Native.Proxy p = m_Core[i];
                for (int k = 0; k < p.Count; k++)
                    points[k] = new Vector2(p.V[2 * k], p.V[2 * k + 1]);
                if (p.Count == 2)
                    world.AddEdgeChain(points.Slice(0, 2));
                else
                    world.AddPolygon(points.Slice(0, p.Count));
            }
            world.BuildIndex();
            return world;
        }

        /// <summary>Destroys the Box2D world.</summary>
        public void Dispose() => World.Dispose();

        void Add(B2Body body, B2ShapeDef def)
        {
            def.UserId = m_CoreList.Count + 1;
            B2Fixture fixture = body.CreateFixture(def);
            if (fixture.IsNull || fixture.ChildCount != 1)
                throw new InvalidOperationException("Box2D rejected a level fixture.");
            Native.Proxy proxy = fixture.Proxy(0);
            Native.Proxy core = proxy;
            core.Radius = 0f;
            m_Index.Add(fixture.Handle, m_CoreList.Count);
            m_CoreList.Add(core);
        }
    }
}
