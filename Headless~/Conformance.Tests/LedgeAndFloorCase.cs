using System;
using System.Globalization;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Conformance
{
    /// <summary>
    /// One generated sweep for <see cref="TimeOfImpactSolverTests"/> with two static pieces: a box probe or a circle passes
    /// the top corner of a ledge (the square [−1, 0]², a polygon) a few tolerances from it, never below the TOI target less
    /// the tolerance, and later in the same sweep comes within that of a floor (an edge at y &lt; 0 to the right of the
    /// ledge), which an exact sweep meets. <c>b2World::SolveTOI</c> takes the earliest of the contacts' times of impact, so
    /// the engine may stop the probe at the corner before it reaches the floor. Box2D radii as <see cref="SweepCase"/>'s.
    /// </summary>
    internal sealed class LedgeAndFloorCase
    {
        const float k_Slop = 0.005f;
        const float k_Skin = BodyMapping.Skin;
        const float k_Target = k_Slop; // T as a gap of the core's shapes: Box2D's max(slop, total radius − 3·slop) less the radii the core keeps
        const float k_Tolerance = 0.25f * k_Slop;

        static readonly Vector2[] s_Ledge = { new Vector2(-1f, -1f), new Vector2(0f, -1f), new Vector2(0f, 0f), new Vector2(-1f, 0f) };

        Vector2[] m_Floor;
        Vector2[] m_Probe;
        float m_ProbeRadius; // Box2D's
        bool m_IsBox;

        /// <summary>Probe centre at the start of the sweep.</summary>
        internal Vector2 Start { get; private set; }

        /// <summary>Probe centre at the end of the sweep.</summary>
        internal Vector2 End { get; private set; }

        /// <summary>False when the draw does not make the case (the pass gets below T − tolerance, or a start near a piece).</summary>
        internal bool IsUsable { get; private set; }

        internal static LedgeAndFloorCase Make(Random rng)
        {
            var c = new LedgeAndFloorCase { m_IsBox = rng.Next(2) == 0 };
            float bottom; // the probe's reach below its centre, as the core sweeps it (no skin)
            if (c.m_IsBox)
            {
                var h = new Vector2(Range(rng, 0.05f, 0.4f), Range(rng, 0.05f, 0.4f));
                c.m_Probe = new[] { -h, new Vector2(h.X, -h.Y), h, new Vector2(-h.X, h.Y) };
                c.m_ProbeRadius = k_Skin;
                bottom = h.Y;
            }
            else
            {
                c.m_Probe = new[] { Vector2.Zero };
                c.m_ProbeRadius = Range(rng, 0.05f, 0.5f);
                bottom = c.m_ProbeRadius - k_Skin;
            }

            // The pose closest to the corner (0, 0): the gap g in [T − tol, T + 2·tol], in a direction up and to the right.
            float g = Range(rng, k_Target - k_Tolerance, k_Target + 2f * k_Tolerance);
            var towards = Direction(Range(rng, 0.02f, 1.55f));
            Vector2 pose = c.m_IsBox ? g * towards + c.m_Probe[2] : (bottom + g) * towards;
            Vector2 motion = Range(rng, 0.05f, 0.6f) * Direction(Range(rng, -1.3f, -0.05f));
            float before = Range(rng, 0.2f, 0.7f);
            c.Start = pose - before * motion;
            c.End = pose + (1f - before) * motion;

            // The floor: its gap reaches T − tolerance at a later fraction of the sweep.
            float meet = Range(rng, before + 0.05f, 0.98f);
            float y = Vector2.Lerp(c.Start, c.End, meet).Y - bottom - (k_Target - k_Tolerance);
            c.m_Floor = new[] { new Vector2(0f, y), new Vector2(5f, y) };

            float nearest = float.PositiveInfinity;
            for (int k = 0; k <= 200; k++)
                nearest = Math.Min(nearest, c.Gap(s_Ledge, Vector2.Lerp(c.Start, c.End, k / 200f), bottom));
            c.IsUsable = nearest > k_Target - k_Tolerance && c.Gap(s_Ledge, c.Start, bottom) > 2f * k_Skin && c.Start.Y - bottom - y > 2f * k_Skin;
            return c;
        }

        /// <summary>The engine's choice: 1 when the ledge's time of impact is the earliest, 2 the floor's, 0 none inside the sweep.</summary>
        internal int Box2DStops(out float t)
        {
            bool ledge = Stops(s_Ledge, out float tLedge), floor = Stops(m_Floor, out float tFloor);
            t = ledge && (!floor || tLedge < tFloor) ? tLedge : tFloor;
            return ledge && (!floor || tLedge < tFloor) ? 1 : floor ? 2 : 0;
        }

        /// <summary>The two pieces as the core's reference world sees them (surface ids 1, the ledge, and 2, the floor).</summary>
        internal ReferenceWorld ReferenceWorld()
        {
            var world = new ReferenceWorld();
            world.AddPolygon(s_Ledge);
            world.AddEdgeChain(m_Floor);
            world.BuildIndex();
            return world;
        }

        /// <summary>The probe as the core sweeps it (<see cref="BodyMapping"/>'s mapping).</summary>
        internal ProbeShape ReferenceProbe() => m_IsBox ? ProbeShape.Box(2f * m_Probe[2]) : ProbeShape.Circle(m_ProbeRadius - k_Skin);

        /// <inheritdoc />
        public override string ToString()
        {
            string P(Vector2 v) => string.Format(CultureInfo.InvariantCulture, "({0:R}, {1:R})", v.X, v.Y);
            return $"{(m_IsBox ? "box " + P(m_Probe[2]) : "circle r " + m_ProbeRadius.ToString("R", CultureInfo.InvariantCulture))}, floor y "
                + m_Floor[0].Y.ToString("R", CultureInfo.InvariantCulture) + $", sweep {P(Start)} → {P(End)}";
        }

        bool Stops(Vector2[] piece, out float t)
        {
            B2Geometry.ToiState state = B2Geometry.TimeOfImpact(B2Geometry.MakeProxy(piece, k_Skin), B2Geometry.Sweep(Vector2.Zero, Vector2.Zero, Vector2.Zero),
                B2Geometry.MakeProxy(m_Probe, m_ProbeRadius), B2Geometry.Sweep(Vector2.Zero, Start, End), 1f, out t);
            return state == B2Geometry.ToiState.Touching && !(t > 1f - 10f * 1.1920929e-7f); // b2World::SolveTOI: none above 1 − 10·FLT_EPSILON
        }

        float Gap(Vector2[] piece, Vector2 pose, float bottom) =>
            B2Geometry.Distance(B2Geometry.MakeProxy(piece, 0f), B2Geometry.Transform(Vector2.Zero), B2Geometry.MakeProxy(m_Probe, 0f),
                B2Geometry.Transform(pose)).Distance - (m_IsBox ? 0f : bottom);

        static Vector2 Direction(float angle) => new Vector2(MathF.Cos(angle), MathF.Sin(angle));

        static float Range(Random rng, float lo, float hi) => lo + (float)rng.NextDouble() * (hi - lo);
    }
}
