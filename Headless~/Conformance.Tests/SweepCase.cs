using System;
using System.Globalization;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Conformance
{
    /// <summary>
    /// One generated sweep for <see cref="TimeOfImpactSolverTests"/>: a static piece (an edge, a convex polygon or a circle)
    /// and a probe (a circle, a box or a capsule) translating from <see cref="Start"/> to <see cref="End"/>, built so that at
    /// some pose on the way the cores are the TOI target apart, give or take a few tolerances: a boundary point of the
    /// piece (a vertex, with a normal anywhere in its cone, or a face point) and the probe's support point face each other
    /// across that gap, and the motion passes through that pose mostly along the surface. Box2D radii: 0.01 for edges,
    /// polygons and boxes, the radius for circles and capsules.
    /// </summary>
    internal sealed class SweepCase
    {
        const float k_Slop = 0.005f;
        const float k_Skin = BodyMapping.Skin;

        Vector2[] m_Piece;
        float m_PieceRadius;
        Vector2[] m_Probe;
        float m_ProbeRadius;
        int m_ProbeKind; // 0 circle, 1 box, 2 capsule

        /// <summary>Probe centre at the start of the sweep.</summary>
        internal Vector2 Start { get; private set; }

        /// <summary>Probe centre at the end of the sweep.</summary>
        internal Vector2 End { get; private set; }

        /// <summary>Box2D's target core distance max(linearSlop, total radius − 3·linearSlop).</summary>
        internal float CoreTarget => Math.Max(k_Slop, m_PieceRadius + m_ProbeRadius - 3f * k_Slop);

        /// <summary>False when the probe already touches the piece (by Box2D's manifold distance) at the start.</summary>
        internal bool IsUsable { get; private set; }

        internal static SweepCase Make(Random rng)
        {
            var c = new SweepCase();
            Vector2 centre = new Vector2(Range(rng, -5f, 5f), Range(rng, -5f, 5f));
            int pieceKind = rng.Next(3);
            float angle = Range(rng, 0f, 2f * MathF.PI);
            if (pieceKind == 0)
            {
                Vector2 half = Range(rng, 0.2f, 2f) * Direction(angle);
                c.m_Piece = new[] { centre - half, centre + half };
                c.m_PieceRadius = k_Skin;
            }
            else if (pieceKind == 1)
            {
                int k = 3 + rng.Next(4);
                float size = Range(rng, 0.2f, 1.5f);
                c.m_Piece = new Vector2[k];
                for (int v = 0; v < k; v++)
                    c.m_Piece[v] = centre + size * Direction(angle + v * 2f * MathF.PI / k);
                c.m_PieceRadius = k_Skin;
            }
            else
            {
                c.m_Piece = new[] { centre };
                c.m_PieceRadius = Range(rng, 0.1f, 1f);
            }

            c.m_ProbeKind = rng.Next(3);
            if (c.m_ProbeKind == 0)
            {
                c.m_Probe = new[] { Vector2.Zero };
                c.m_ProbeRadius = Range(rng, 0.05f, 0.6f);
            }
            else if (c.m_ProbeKind == 1)
            {
                var h = new Vector2(Range(rng, 0.05f, 0.5f), Range(rng, 0.05f, 0.5f));
                c.m_Probe = new[] { -h, new Vector2(h.X, -h.Y), h, new Vector2(-h.X, h.Y) };
                c.m_ProbeRadius = k_Skin;
            }
            else
            {
                float a = Range(rng, 0.05f, 0.6f);
                c.m_Probe = new[] { new Vector2(0f, -a), new Vector2(0f, a) };
                c.m_ProbeRadius = Range(rng, 0.05f, 0.4f);
            }

            // A boundary point q of the piece and an outward normal n there (a vertex: anywhere in its normal cone).
            Vector2 q, n;
            int count = c.m_Piece.Length;
            if (count == 1)
            {
                n = Direction(Range(rng, 0f, 2f * MathF.PI));
                q = c.m_Piece[0];
            }
            else if (count == 2)
            {
                int v = rng.Next(2);
                Vector2 away = Vector2.Normalize(c.m_Piece[v] - c.m_Piece[1 - v]);
                var side = new Vector2(-away.Y, away.X);
                if (rng.Next(2) == 0)
                    side = -side;
                if (rng.NextDouble() < 0.6)
                {
                    q = c.m_Piece[v];
                    float turn = Range(rng, 0f, 0.5f * MathF.PI);
                    n = MathF.Cos(turn) * away + MathF.Sin(turn) * side;
                }
                else
                {
                    q = Vector2.Lerp(c.m_Piece[0], c.m_Piece[1], (float)rng.NextDouble());
                    n = side;
                }
            }
            else
            {
                int v = rng.Next(count);
                Vector2 next = c.m_Piece[(v + 1) % count], prev = c.m_Piece[(v + count - 1) % count];
                Vector2 nOut = Outward(c.m_Piece[v], next, centre), nIn = Outward(prev, c.m_Piece[v], centre);
                if (rng.NextDouble() < 0.6)
                {
                    q = c.m_Piece[v];
                    n = Vector2.Normalize(Vector2.Lerp(nIn, nOut, (float)rng.NextDouble()));
                }
                else
                {
                    q = Vector2.Lerp(c.m_Piece[v], next, (float)rng.NextDouble());
                    n = nOut;
                }
            }

            // The probe's support point toward the piece, placed the target plus δ from q along n.
            Vector2 support = c.m_Probe[0];
            foreach (Vector2 p in c.m_Probe)
                if (Vector2.Dot(p, n) < Vector2.Dot(support, n))
                    support = p;
            float gap = c.CoreTarget + Range(rng, -2f, 3f) * 0.25f * k_Slop;
            Vector2 pose = q + gap * n - support;
            var tangent = new Vector2(-n.Y, n.X);
            float phi = Range(rng, -0.3f, 0.6f);
            Vector2 motion = Range(rng, 0.02f, 0.6f) * (MathF.Cos(phi) * (rng.Next(2) == 0 ? tangent : -tangent) - MathF.Sin(phi) * n);
            float before = Range(rng, 0.5f, 1f);
            c.Start = pose - before * motion;
            c.End = pose + (1f - before) * motion;
            c.IsUsable = c.CoreDistance(c.Start, out _, out _) > c.m_PieceRadius + c.m_ProbeRadius;
            return c;
        }

        /// <summary><c>b2TimeOfImpact</c> of the sweep: true when it reports touching before the end (a TOI event of the step).</summary>
        internal bool Box2DStops(out float t)
        {
            Native.Proxy piece = B2Geometry.MakeProxy(m_Piece, m_PieceRadius), probe = B2Geometry.MakeProxy(m_Probe, m_ProbeRadius);
            B2Geometry.ToiState state = B2Geometry.TimeOfImpact(piece, B2Geometry.Sweep(Vector2.Zero, Vector2.Zero, Vector2.Zero),
                probe, B2Geometry.Sweep(Vector2.Zero, Start, End), 1f, out t);
            return state == B2Geometry.ToiState.Touching && !(t > 1f - 10f * 1.1920929e-7f); // b2World::SolveTOI: none above 1 − 10·FLT_EPSILON
        }

        /// <summary>Core distance (no radii) between the piece and the probe centred at <paramref name="pose"/>, by <c>b2Distance</c>.</summary>
        internal float CoreDistance(Vector2 pose, out Vector2 normal, out Vector2 point)
        {
            Native.DistanceOutput o = B2Geometry.Distance(B2Geometry.MakeProxy(m_Piece, 0f), B2Geometry.Transform(Vector2.Zero),
                B2Geometry.MakeProxy(m_Probe, 0f), B2Geometry.Transform(pose));
            point = new Vector2(o.Ax, o.Ay);
            Vector2 d = new Vector2(o.Bx, o.By) - point;
            float length = d.Length();
            normal = length > 0f ? d / length : default;
            return o.Distance;
        }

        /// <summary>The smallest core distance over 501 poses of the sweep (the plain distance rule's view).</summary>
        internal float MinCoreDistance()
        {
            float best = float.PositiveInfinity;
            for (int k = 0; k <= 500; k++)
                best = Math.Min(best, CoreDistance(Vector2.Lerp(Start, End, k / 500f), out _, out _));
            return best;
        }

        /// <summary>The piece as the core's reference world sees it: Box2D's radius less the 0.01 skin the contact offset stands for.</summary>
        internal ReferenceWorld ReferenceWorld()
        {
            var world = new ReferenceWorld();
            if (m_Piece.Length == 1)
                world.AddCircle(m_Piece[0], m_PieceRadius - k_Skin);
            else if (m_Piece.Length == 2)
                world.AddEdgeChain(m_Piece);
            else
                world.AddPolygon(m_Piece);
            world.BuildIndex();
            return world;
        }

        /// <summary>The probe as the core sweeps it (<see cref="BodyMapping"/>'s mapping).</summary>
        internal ProbeShape ReferenceProbe()
        {
            if (m_ProbeKind == 0)
                return ProbeShape.Circle(m_ProbeRadius - k_Skin);
            if (m_ProbeKind == 1)
                return ProbeShape.Box(2f * m_Probe[2]);
            float a = m_Probe[1].Y;
            return ProbeShape.Capsule(new Vector2(2f * (m_ProbeRadius - k_Skin), 2f * (a + m_ProbeRadius) - 2f * k_Skin));
        }

        /// <inheritdoc />
        public override string ToString()
        {
            string P(Vector2 v) => string.Format(CultureInfo.InvariantCulture, "({0:R}, {1:R})", v.X, v.Y);
            return $"piece [{string.Join(" ", Array.ConvertAll(m_Piece, P))}] r {m_PieceRadius.ToString("R", CultureInfo.InvariantCulture)}, "
                + $"probe [{string.Join(" ", Array.ConvertAll(m_Probe, P))}] r {m_ProbeRadius.ToString("R", CultureInfo.InvariantCulture)}, "
                + $"sweep {P(Start)} → {P(End)}";
        }

        static Vector2 Outward(Vector2 a, Vector2 b, Vector2 centre)
        {
            Vector2 e = Vector2.Normalize(b - a);
            var n = new Vector2(e.Y, -e.X);
            return Vector2.Dot(n, a - centre) >= 0f ? n : -n;
        }

        static Vector2 Direction(float angle) => new Vector2(MathF.Cos(angle), MathF.Sin(angle));

        static float Range(Random rng, float lo, float hi) => lo + (float)rng.NextDouble() * (hi - lo);
    }
}
