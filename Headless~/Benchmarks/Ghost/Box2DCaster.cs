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
                return false;
            hit = new CastHit(new Vector2(h.Px, h.Py), new Vector2(h.Nx, h.Ny), start + h.Fraction * d, h.Fraction, (int)h.UserId, h.StartedInside != 0);
            return true;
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
