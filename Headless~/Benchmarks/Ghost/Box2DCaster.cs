using System;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// An <see cref="ISegmentCaster"/> answered by Box2D 2.4.1 itself, over the static fixtures of a <see cref="Box2DLevel"/>:
    /// what a Unity caster does through <c>Physics2D</c>, without Unity, and like <c>Physics2D.CircleCast</c> one native call
    /// per cast. A point probe with no inflation is a <c>b2World::RayCast</c>; anything else is one
    /// <see cref="B2World.Sweep"/> (<c>td_world_sweep</c>): the broad phase over the swept box, then <c>b2ShapeCast</c> of the
    /// probe's <c>b2DistanceProxy</c> (core points, radius = probe radius + inflation) against each fixture the sweep may
    /// reach, nearest first, inside the shim.
    /// <para>
    /// Geometry: a fixture is its core (Box2D's edge or polygon without its 0.01 skin); the solver's contact skin stands for that
    /// skin. <c>b2ShapeCast</c> stops at core distance σ = max(0.01, r_A + r_B − 0.01) with r_A = 0.01, that is σ = probe radius +
    /// inflation (≥ 0.01), reached by conservative advancement from outside and stopped anywhere within 0.5·linearSlop
    /// (2.5 mm) of it: never later than the true first touch, as a conservative sweep requires. An exact sweep then advances
    /// the fraction to σ with <c>b2Distance</c>, so a contact just past the sweep's end is not reported inside it.
    /// <c>b2ShapeCast</c> reports nothing for shapes that start within its tolerance of σ: those are measured with
    /// <c>b2Distance</c> (cores, no radii); within σ they are reported at fraction 0 as <see cref="CastHit.StartedInside"/> (an
    /// exact sweep keeps them only when the motion goes into them), just outside it they are advanced to σ as above. Equal
    /// fractions go to the lower surface id (the fixture's user id, its table index + 1).
    /// </para>
    /// Allocation-free per cast; not thread-safe (the ray buffer is shared).
    /// </summary>
    public struct Box2DCaster : ISegmentCaster
    {
        readonly Box2DLevel m_Level;
        readonly Native.RayHit[] m_Rays;
        readonly Native.Proxy m_Probe;
        readonly bool m_IsPoint;
        readonly Vector2 m_HalfExtent;
        readonly int[] m_Candidates;
        readonly float m_BoundingRadius;

        /// <summary>Creates a caster that sweeps <paramref name="probe"/> through <paramref name="level"/>.</summary>
        /// <param name="level">The Box2D world and its fixture table.</param>
        /// <param name="probe">The body (point, circle, box or capsule), never rotated.</param>
        public Box2DCaster(Box2DLevel level, ProbeShape probe)
        {
            m_Level = level ?? throw new ArgumentNullException(nameof(level));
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
            m_HalfExtent = count == 1 ? new Vector2(radius) : new Vector2(MathF.Abs(points[0].X), MathF.Abs(points[0].Y)) + new Vector2(radius);
            m_Candidates = new int[64];
            m_BoundingRadius = count == 1 ? radius : m_HalfExtent.Length();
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

            if (!m_Level.World.Sweep(m_Probe, start, query.End, inflation, query.Conservative, out Native.SweepHit h))
                return !query.Conservative && query.ImpactTolerance > 0f && Impact(query, out hit);
            // A time-of-impact question that hits is answered by the sweep alone: Box2D could stop earlier on another fixture the
            // probe passes by a vertex, in the same step (ReferenceCaster looks for that stop; the benchmark measures steps).
            hit = new CastHit(new Vector2(h.Px, h.Py), new Vector2(h.Nx, h.Ny), start + h.Fraction * d, h.Fraction, (int)h.UserId, h.StartedInside != 0);
            return true;
        }

        /// <summary>
        /// The rest of a time-of-impact question whose sweep missed (<see cref="SweepQuery.ImpactTolerance"/>): Box2D's
        /// time-of-impact solver as the core follows it (<see cref="EngineTimeOfImpact"/>), for every fixture whose box lies
        /// within the target plus the tolerance of the sweep (candidates from the level's table of boxes,
        /// <see cref="Box2DLevel.Overlapping"/>, no native call) and whose core the probe's path comes that near, each gap a
        /// <c>b2Distance</c> between the fixture's core and the probe. The earliest stop is reported as it is
        /// (<see cref="CastHit.TimeOfImpactStop"/>).
        /// </summary>
        bool Impact(in SweepQuery query, out CastHit hit)
        {
            hit = default;
            float tolerance = query.ImpactTolerance;
            float target = MathF.Max(query.Inflation, 0f) + tolerance;
            Vector2 start = query.Start, end = query.End, d = end - start;
            Vector2 extent = m_HalfExtent + new Vector2(target + tolerance);
            int found = m_Level.Overlapping(Vector2.Min(start, end) - extent, Vector2.Max(start, end) + extent, m_Candidates);
            float bestT = float.PositiveInfinity;
            int best = -1;
            Vector2 bestNormal = default, bestPoint = default;
            for (int i = 0; i < found; i++)
            {
                // The solver stops only where the gap is below T + tolerance, so not on a fixture the path stays farther from.
                int index = m_Candidates[i];
                if (!NearPath(m_Level.Core(index), start, d, m_BoundingRadius + target + tolerance) ||
                    !Stops(index, start, end, target, tolerance, out EngineTimeOfImpact solver, out Vector2 point) || !(solver.Fraction < bestT))
                {
                    continue;
                }
                bestT = solver.Fraction;
                best = index;
                bestNormal = solver.Normal;
                bestPoint = point;
            }

            if (best < 0)
                return false;
            hit = CastHit.TimeOfImpactStop(bestPoint, bestNormal, start + bestT * d, bestT, best + 1);
            return true;
        }

        /// <summary>The solver for fixture <paramref name="index"/> over the sweep, fed <c>b2Distance</c> gaps: true when it stops inside it.</summary>
        bool Stops(int index, Vector2 start, Vector2 end, float target, float tolerance, out EngineTimeOfImpact solver, out Vector2 point)
        {
            Native.Transform identity = B2Geometry.Transform(Vector2.Zero);
            solver = new EngineTimeOfImpact(start, end, target, tolerance);
            point = default;
            while (solver.Next(out Vector2 pose))
            {
                Native.DistanceOutput o = B2Geometry.Distance(m_Level.Core(index), identity, m_Probe, B2Geometry.Transform(pose));
                var a = new Vector2(o.Ax, o.Ay);
                Vector2 n = new Vector2(o.Bx, o.By) - a;
                float length = n.Length();
                solver.Measure(length > 0f ? o.Distance : 0f, length > 0f ? n / length : default);
                point = a; // the last measurement is the stop's
            }
            return solver.Stopped;
        }

        /// <summary>
        /// Whether the probe centre's path start → start + d comes within <paramref name="radius"/> of a fixture's core outline:
        /// the core's closed-form capsule entry (<see cref="CapsuleBound.Entry"/>, never later than the touch) for each edge,
        /// or for its one point.
        /// </summary>
        static unsafe bool NearPath(in Native.Proxy core, Vector2 start, Vector2 d, float radius)
        {
            int count = core.Count;
            for (int k = 0; k < count; k++)
            {
                int next = count <= 2 ? Math.Min(k + 1, count - 1) : (k + 1) % count;
                var p = new Vector2(core.V[2 * k], core.V[2 * k + 1]);
                var q = new Vector2(core.V[2 * next], core.V[2 * next + 1]);
                if (CapsuleBound.Entry(p - start, q - start, radius, d, 1f, out _))
                    return true;
                if (count == 2)
                    break;
            }
            return false;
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
    }
}
