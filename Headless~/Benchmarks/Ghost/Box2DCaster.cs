using System;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// An <see cref="ISegmentCaster"/> answered by Box2D 2.4.1 itself, over the static fixtures of a <see cref="Box2DLevel"/>:
    /// what a Unity caster does through <c>Physics2D</c>, without Unity. A point probe with no inflation is a
    /// <c>b2World::RayCast</c>; anything else sweeps the probe's <c>b2DistanceProxy</c> (core points, radius = probe radius +
    /// inflation) with <c>b2ShapeCast</c> against every fixture <c>b2World::QueryAABB</c> returns for the swept box.
    /// <para>
    /// Geometry: a fixture is its core (Box2D's edge or polygon without its 0.01 skin); the solver's contact skin stands for that
    /// skin. <c>b2ShapeCast</c> stops at core distance σ = max(0.01, r_A + r_B − 0.01) with r_A = 0.01, that is σ = probe radius +
    /// inflation (≥ 0.01), reached by conservative advancement from outside and stopped anywhere within 0.5·linearSlop
    /// (2.5 mm) of it: never later than the true first touch, as a conservative sweep requires. An exact sweep then advances
    /// the fraction to σ with <c>b2Distance</c> (<see cref="Advance"/>), so a contact just past the sweep's end is not reported
    /// inside it. <c>b2ShapeCast</c> reports nothing for shapes that start within its tolerance of σ: those are measured with
    /// <c>b2Distance</c> (cores, no radii); within σ they are reported at fraction 0 as <see cref="CastHit.StartedInside"/> (an
    /// exact sweep keeps them only when the motion goes into them), just outside it they are advanced to σ as above.
    /// </para>
    /// Allocation-free per cast (buffers are made once); not thread-safe (the level's buffers are shared).
    /// </summary>
    public struct Box2DCaster : ISegmentCaster
    {
        const float k_Sigma = 0.01f; // b2_polygonRadius: the smallest target distance b2ShapeCast uses
        const float k_Tolerance = 0.0025f; // b2ShapeCast's tolerance, 0.5·b2_linearSlop
        const int k_AdvanceIterations = 32; // conservative advancement to σ: a flat face takes one step, a corner a few
        readonly Box2DLevel m_Level;
        readonly IntPtr[] m_Found;
        readonly int[] m_Candidates;
        readonly float[] m_Entries;
        readonly Native.RayHit[] m_Rays;
        readonly Native.Proxy m_Probe;
        readonly Vector2 m_HalfExtent;
        readonly bool m_IsPoint;

        /// <summary>Creates a caster that sweeps <paramref name="probe"/> through <paramref name="level"/>.</summary>
        /// <param name="level">The Box2D world and its fixture table.</param>
        /// <param name="probe">The body (point, circle, box or capsule), never rotated.</param>
        public Box2DCaster(Box2DLevel level, ProbeShape probe)
        {
            m_Level = level ?? throw new ArgumentNullException(nameof(level));
            m_Found = new IntPtr[level.FixtureCount + 16];
            m_Candidates = new int[level.FixtureCount + 16];
            m_Entries = new float[level.FixtureCount + 16];
            m_Rays = new Native.RayHit[4];
            Vector2 half = 0.5f * probe.Size;
            Span<Vector2> points = stackalloc Vector2[4];
            int count;
            float radius = 0f;
            switch (probe.Kind)
            {
                case CastShape.Circle:
                    points[0] = Vector2.Zero;
                    count = 1;
                    radius = probe.Radius;
                    break;
                case CastShape.Capsule when half.Y > probe.Radius:
                    points[0] = new Vector2(0f, probe.Radius - half.Y);
                    points[1] = new Vector2(0f, half.Y - probe.Radius);
                    count = 2;
                    radius = probe.Radius;
                    break;
                case CastShape.Capsule:
                    points[0] = Vector2.Zero;
                    count = 1;
                    radius = probe.Radius;
                    break;
                case CastShape.Box when half.X > 0f && half.Y > 0f:
                    points[0] = -half;
                    points[1] = new Vector2(half.X, -half.Y);
                    points[2] = half;
                    points[3] = new Vector2(-half.X, half.Y);
                    count = 4;
                    break;
                default:
                    points[0] = Vector2.Zero;
                    count = 1;
                    break;
            }
            m_Probe = B2Geometry.MakeProxy(points.Slice(0, count), radius);
            m_HalfExtent = Vector2.Max(half, new Vector2(radius));
            m_IsPoint = probe.Kind == CastShape.Ray || (count == 1 && radius == 0f);
        }

        /// <inheritdoc />
        public bool SupportsProbe => m_Level != null;

        /// <inheritdoc />
        public bool Cast(in SweepQuery query, out CastHit hit)
        {
            hit = default;
            Vector2 start = query.Start, d = query.End - query.Start;
            float inflation = MathF.Max(query.Inflation, 0f);
            if (m_Level == null || !FiniteMath.IsFinite(start) || !FiniteMath.IsFinite(query.End) || !FiniteMath.IsFinite(inflation))
                return false;
            if (m_IsPoint && inflation == 0f)
                return Ray(start, query.End, out hit);

            float radius = m_Probe.Radius + inflation;
            float sigma = MathF.Max(k_Sigma, radius);
            Vector2 reach = m_HalfExtent + new Vector2(inflation + k_Sigma);
            Vector2 lower = Vector2.Min(start, query.End) - reach, upper = Vector2.Max(start, query.End) + reach;
            int found = Math.Min(m_Level.World.QueryAabb(lower, upper, m_Found), m_Found.Length);

            Native.Proxy probe = m_Probe;
            probe.Radius = radius;
            Native.Proxy probeCore = m_Probe;
            probeCore.Radius = 0f;
            Native.Transform identity = B2Geometry.Transform(Vector2.Zero);
            Native.Transform atStart = B2Geometry.Transform(start);
            float noise = 1e-6f * (1f + d.Length());
            float best = float.PositiveInfinity;
            int bestIndex = -1;
            Vector2 bestNormal = default, bestPoint = default;
            bool bestInside = false;
            // Like Box2D's own tree casts (b2DynamicTree::RayCast clips its segment to the best fraction so far): the
            // fixtures whose box (grown by the probe's reach) the sweep enters, visited in order of entry, stopping once the
            // next entry lies beyond the best contact, which no fixture entered later can beat.
            int candidates = 0;
            for (int k = 0; k < found; k++)
            {
                int i = m_Level.IndexOf(m_Found[k]);
                if (i < 0 || !SegmentMeetsBox(m_Level.Min(i) - reach, m_Level.Max(i) + reach, start, d, out float entry))
                    continue; // the broad phase's fat box was met, the fixture's own (grown by the probe's reach) is not
                int at = candidates++;
                for (; at > 0 && m_Entries[at - 1] > entry; at--)
                {
                    m_Entries[at] = m_Entries[at - 1];
                    m_Candidates[at] = m_Candidates[at - 1];
                }
                m_Entries[at] = entry;
                m_Candidates[at] = i;
            }

            for (int k = 0; k < candidates; k++)
            {
                if (m_Entries[k] > best || (query.Conservative && bestIndex >= 0 && m_Entries[k] >= best))
                    break; // entered after the best contact (conservative: no earlier than it, only the fraction matters)
                int i = m_Candidates[k];
                Vector2 min = m_Level.Min(i) - reach, max = m_Level.Max(i) + reach;
                // b2ShapeCast first: a hit at λ > 0 proves the start clear (its first separating plane lay beyond σ); λ = 0 means
                // touching at the start. Only when it reports nothing and the probe starts within the fixture's reach is
                // b2Distance asked whether it starts within σ (b2ShapeCast reports no initial overlap).
                bool cast = B2Geometry.ShapeCast(m_Level.Skinned(i), identity, probe, atStart, d, out Native.CastOutput output);
                if (cast && output.Lambda > 0f)
                {
                    float t = Math.Min(output.Lambda, 1f);
                    var n = new Vector2(output.Nx, output.Ny);
                    var point = new Vector2(output.Px, output.Py) - k_Sigma * n; // b2ShapeCast's point lies on A's skin
                    if (!query.Conservative && (t < best || (t == best && i < bestIndex)))
                        t = Advance(i, probeCore, start, d, t, sigma, ref n, ref point);
                    if (t < best || (t == best && i < bestIndex))
                    {
                        best = t;
                        bestIndex = i;
                        bestNormal = n;
                        bestPoint = point;
                        bestInside = false;
                    }
                    continue;
                }

                // λ = 0 (b2ShapeCast converged at the start, within its tolerance of σ) or no result: whether the probe
                // starts within σ is measured with b2Distance, since b2ShapeCast's "touching" reaches 2.5 mm past σ.
                bool nearStart = start.X >= min.X && start.X <= max.X && start.Y >= min.Y && start.Y <= max.Y;
                if (!cast && !nearStart)
                    continue;
                Native.DistanceOutput gap = B2Geometry.Distance(m_Level.Core(i), identity, probeCore, atStart);
                if (gap.Distance > sigma + 2f * k_Tolerance)
                    continue; // clear at the start, and b2ShapeCast found no contact
                Vector2 onSurface = new Vector2(gap.Ax, gap.Ay);
                Vector2 away = new Vector2(gap.Bx, gap.By) - onSurface;
                Vector2 normal = gap.Distance > 1e-6f ? away / gap.Distance
                    : cast ? new Vector2(output.Nx, output.Ny) : d.LengthSquared() > 0f ? -Vector2.Normalize(d) : Vector2.Zero;
                if (gap.Distance > sigma)
                {
                    // Within b2ShapeCast's tolerance of σ at the start, where it refuses to cast ("initial overlap") or
                    // reports λ = 0: the contact, if any, is found by advancing along the normal (below).
                    float t = Advance(i, probeCore, start, d, 0f, sigma, ref normal, ref onSurface);
                    if (t <= 1f && (t < best || (t == best && i < bestIndex)))
                    {
                        best = t;
                        bestIndex = i;
                        bestNormal = normal;
                        bestPoint = onSurface;
                        bestInside = false;
                    }
                    continue;
                }

                bool into = Vector2.Dot(normal, d) < -noise || d.LengthSquared() <= noise * noise;
                if ((query.Conservative || into) && (0f < best || (best == 0f && i < bestIndex)))
                {
                    best = 0f;
                    bestIndex = i;
                    bestNormal = normal;
                    bestPoint = onSurface;
                    bestInside = true;
                }
            }

            if (bestIndex < 0)
                return false;
            hit = new CastHit(bestPoint, bestNormal, start + best * d, best, bestIndex + 1, bestInside);
            return true;
        }

        /// <summary>
        /// Conservative advancement with <c>b2Distance</c> from fraction <paramref name="t"/> to where the cores of fixture
        /// <paramref name="i"/> and the probe are σ apart: b2ShapeCast stops anywhere within 0.5·linearSlop of σ and refuses
        /// to start that close. Each step moves t by (gap − σ) / v_n, v_n the approach speed along the current normal; the gap
        /// to a convex shape is convex along the sweep, so the steps never pass the contact, and a flat face is reached in one.
        /// Returns +∞ when the probe turns away first, the contact lies beyond the sweep's end, or the gap never comes within
        /// 1e-5 of σ (a graze within b2ShapeCast's tolerance that does not touch).
        /// </summary>
        float Advance(int i, in Native.Proxy probeCore, Vector2 start, Vector2 d, float t, float sigma, ref Vector2 normal, ref Vector2 point)
        {
            Native.Transform identity = B2Geometry.Transform(Vector2.Zero);
            for (int iteration = 0; iteration < k_AdvanceIterations; iteration++)
            {
                Native.DistanceOutput gap = B2Geometry.Distance(m_Level.Core(i), identity, probeCore, B2Geometry.Transform(start + t * d));
                var onSurface = new Vector2(gap.Ax, gap.Ay);
                if (gap.Distance > 1e-6f)
                {
                    normal = (new Vector2(gap.Bx, gap.By) - onSurface) / gap.Distance;
                    point = onSurface;
                }
                float excess = gap.Distance - sigma;
                if (excess <= 1e-5f)
                    return t;
                float approach = -Vector2.Dot(normal, d);
                if (!(approach > 0f))
                    return float.PositiveInfinity;
                t += excess / approach;
                if (t > 1f)
                    return float.PositiveInfinity;
            }
            // Not within 1e-5 of σ after every step: a graze that b2ShapeCast's tolerance (2.5 mm) took for a contact, where
            // the gap creeps towards σ past a corner without reaching it. No contact.
            return float.PositiveInfinity;
        }

        bool Ray(Vector2 from, Vector2 to, out CastHit hit)
        {
            hit = default;
            if (m_Level.World.RayCast(from, to, m_Rays) == 0)
                return false;
            Native.RayHit r = m_Rays[0]; // nearest first
            int index = m_Level.IndexOf(r.Fixture);
            if (index < 0)
                return false;
            var point = new Vector2(r.Px, r.Py);
            hit = new CastHit(point, new Vector2(r.Nx, r.Ny), point, r.Fraction, index + 1, false);
            return true;
        }

        // Slab test: does start + t·d, t in [0, 1], meet the box, and at which t does it enter? A component too small to
        // divide by keeps its coordinate.
        static bool SegmentMeetsBox(Vector2 min, Vector2 max, Vector2 start, Vector2 d, out float entry)
        {
            float t0 = 0f, t1 = 1f;
            bool meets = Slab(min.X, max.X, start.X, d.X, ref t0, ref t1) && Slab(min.Y, max.Y, start.Y, d.Y, ref t0, ref t1);
            entry = t0;
            return meets;
        }

        static bool Slab(float min, float max, float p, float u, ref float t0, ref float t1)
        {
            if (MathF.Abs(u) < 1e-20f)
                return p >= min && p <= max;
            float ta = (min - p) / u, tb = (max - p) / u;
            t0 = MathF.Max(t0, MathF.Min(ta, tb));
            t1 = MathF.Min(t1, MathF.Max(ta, tb));
            return t0 <= t1;
        }
    }
}
