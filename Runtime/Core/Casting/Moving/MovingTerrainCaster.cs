using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// An <see cref="ISegmentCaster"/> over a static world (any caster) plus moving terrain (<see cref="TerrainMover"/>s):
    /// each mover is cast in its own frame, and the earliest hit of all wins (the static world on a tie). Needs the
    /// query's <see cref="SweepQuery.StartTime"/>/<see cref="SweepQuery.EndTime"/>, which the solvers fill.
    /// <para>
    /// <b>Mover frame.</b> The map y = pivot + R(−θ)·(x − pivot − u·t) takes world points at time t to the mover's shapes as
    /// given at time 0. For a mover that only translates (ω = 0) it is a translation that changes linearly with time, so the
    /// probe's straight segment from (p_a, t_a) to (p_b, t_b) maps to the straight segment y_a → y_b, travelled linearly in
    /// time: one exact cast of the static shapes, and the hit's fraction is the world segment's. <b>Rotating movers</b> are
    /// sub-stepped: the segment is split into n pieces and the angle frozen at each piece's middle time, so a shape point at
    /// distance R from the pivot is off by at most |ω|·R·Δt/(2n); n is chosen so that this is at most
    /// <see cref="RotationTolerance"/>, up to <see cref="MaxRotationPieces"/> pieces. Only rotation-invariant probes (point and
    /// circle) can be cast in a rotated frame: with a rotating mover and a box or capsule probe, <see cref="SupportsProbe"/>
    /// is false (the solvers then report <see cref="LandingStatus.UnsupportedProbe"/>, never a wrong answer).
    /// </para>
    /// <para>
    /// <b>Conservative queries</b> map the chord the same way, with the angle at the middle time, and grow the inflation by
    /// |u|·Δt + |ω|·R·Δt/2: a path point within the inflation I of some chord point (at another time, for the fixed-step
    /// polyline) lands within I + |u|·Δt of that chord point's image, and freezing the angle moves the shapes by at most the
    /// second term. Such hits report fraction 0 (always allowed).
    /// </para>
    /// </summary>
    /// <typeparam name="TStatic">The caster of the static world; a struct is held in place, never boxed.</typeparam>
    internal struct MovingTerrainCaster<TStatic> : ISegmentCaster, ISurfaceMotion
        where TStatic : ISegmentCaster
    {
        /// <summary>Largest shape error accepted from freezing a rotating mover's angle over a piece of segment (world units).</summary>
        public const float RotationTolerance = 1e-3f;

        /// <summary>Most pieces a segment is split into against one rotating mover.</summary>
        public const int MaxRotationPieces = 16;

        const float k_InflationMargin = 1e-4f;
        const float k_InflationFloor = 1e-6f;

        TStatic m_Static;
        readonly TerrainMover[] m_Movers;
        readonly ReferenceCaster[] m_Casters;
        readonly float[] m_Reach;
        readonly bool m_Supported;

        /// <summary>Creates the caster. Allocates its per-mover arrays once; casts never allocate.</summary>
        /// <param name="staticCaster">Casts the static world (use a caster over an empty world for none).</param>
        /// <param name="probe">The body swept against the movers; should be the static caster's probe.</param>
        /// <param name="movers">The moving terrain; copied.</param>
        /// <exception cref="ArgumentException">A mover without a world or with a non-finite value.</exception>
        public MovingTerrainCaster(TStatic staticCaster, ProbeShape probe, ReadOnlySpan<TerrainMover> movers)
        {
            m_Static = staticCaster;
            m_Movers = movers.ToArray();
            m_Casters = new ReferenceCaster[movers.Length];
            m_Reach = new float[movers.Length];
            bool rotationInvariant = probe.Kind == CastShape.Ray || probe.Kind == CastShape.Circle;
            bool supported = true;
            for (int i = 0; i < m_Movers.Length; i++)
            {
                if (!m_Movers[i].IsValid)
                    throw new ArgumentException($"Mover {i} has no world or a non-finite velocity, angular velocity or pivot.", nameof(movers));
                m_Casters[i] = new ReferenceCaster(m_Movers[i].World, probe);
                m_Reach[i] = Reach(m_Movers[i]);
                if (m_Movers[i].AngularVelocity != 0f && !rotationInvariant)
                    supported = false;
            }
            m_Supported = supported;
        }

        /// <summary>The static world's caster (as it is after the casts so far).</summary>
        public TStatic StaticCaster => m_Static;

        /// <summary>False when the static caster cannot sweep its probe, or a mover rotates and the probe is a box or capsule.</summary>
        public bool SupportsProbe => m_Supported && m_Static.SupportsProbe;

        /// <summary>The earliest hit of the static world and every mover along <paramref name="query"/>.</summary>
        /// <param name="query">The segment with its start and end times.</param>
        /// <param name="hit">The earliest hit; its point, normal and centroid in world coordinates at the hit time.</param>
        /// <returns>True when anything qualifying was hit.</returns>
        public bool Cast(in SweepQuery query, out CastHit hit)
        {
            bool any = m_Static.Cast(query, out hit);
            if (m_Movers == null)
                return any;
            for (int i = 0; i < m_Movers.Length; i++)
            {
                if (CastMover(i, query, out CastHit moving) && (!any || moving.Fraction < hit.Fraction))
                {
                    hit = moving;
                    any = true;
                }
            }
            return any;
        }

        /// <summary>The velocity of the mover whose id range holds <paramref name="surfaceId"/> at <paramref name="point"/>; zero for static surfaces.</summary>
        /// <param name="surfaceId">A reported surface id.</param>
        /// <param name="point">A point on that surface at <paramref name="time"/> (world units).</param>
        /// <param name="time">Seconds from the prediction start.</param>
        /// <returns>The surface velocity (world units per second).</returns>
        public Vector2 GetSurfaceVelocity(int surfaceId, Vector2 point, float time)
        {
            int mover = MoverOf(surfaceId);
            return mover >= 0 ? m_Movers[mover].VelocityAt(point, time) : Vector2.Zero;
        }

        /// <summary>Index of the mover that reports <paramref name="surfaceId"/>, or −1 (a static surface).</summary>
        /// <param name="surfaceId">A reported surface id.</param>
        /// <returns>The mover's index in the span given to the constructor, or −1.</returns>
        public int MoverOf(int surfaceId)
        {
            if (m_Movers == null)
                return -1;
            for (int i = 0; i < m_Movers.Length; i++)
            {
                int local = surfaceId - m_Movers[i].SurfaceIdOffset;
                if (local >= 1 && local <= m_Movers[i].World.ShapeCount)
                    return i;
            }
            return -1;
        }

        bool CastMover(int index, in SweepQuery query, out CastHit hit)
        {
            TerrainMover mover = m_Movers[index];
            float t0 = query.StartTime, t1 = query.EndTime;
            float duration = Math.Abs(t1 - t0);
            float omega = mover.AngularVelocityRadians;
            float turnReach = Math.Abs(omega) * m_Reach[index] * duration; // |ω|·R·Δt
            if (query.Conservative)
            {
                float angle = omega * 0.5f * (t0 + t1);
                float grow = mover.Velocity.Length() * duration + 0.5f * turnReach;
                float inflation = (query.Inflation + grow) * (1f + k_InflationMargin) + k_InflationFloor;
                var local = new SweepQuery(ToFrame(mover, query.Start, t0, angle), ToFrame(mover, query.End, t1, angle), inflation, true);
                if (!m_Casters[index].Cast(local, out CastHit h))
                {
                    hit = default;
                    return false;
                }
                Vector2 point0 = FromFrame(mover, h.Point, t0, angle);
                hit = new CastHit(point0, TerrainMover.Rotate(h.Normal, angle), query.Start, 0f,
                    h.SurfaceId + mover.SurfaceIdOffset, h.StartedInside, mover.VelocityAt(point0, t0));
                return true;
            }

            int pieces = 1;
            if (turnReach > 0f)
                pieces = (int)Math.Min(MaxRotationPieces, Math.Max(1.0, Math.Ceiling(turnReach / (2f * RotationTolerance))));
            for (int j = 0; j < pieces; j++)
            {
                float fa = (float)j / pieces, fb = (float)(j + 1) / pieces;
                float ta = t0 + fa * (t1 - t0), tb = t0 + fb * (t1 - t0);
                float angle = omega * 0.5f * (ta + tb);
                Vector2 pa = Vector2.Lerp(query.Start, query.End, fa), pb = Vector2.Lerp(query.Start, query.End, fb);
                var local = new SweepQuery(ToFrame(mover, pa, ta, angle), ToFrame(mover, pb, tb, angle), query.Inflation, false);
                if (!m_Casters[index].Cast(local, out CastHit h))
                    continue;
                float fraction = fa + h.Fraction * (fb - fa);
                float time = t0 + fraction * (t1 - t0);
                Vector2 point = FromFrame(mover, h.Point, time, angle);
                hit = new CastHit(point, TerrainMover.Rotate(h.Normal, angle), Vector2.Lerp(query.Start, query.End, fraction), fraction,
                    h.SurfaceId + mover.SurfaceIdOffset, h.StartedInside, mover.VelocityAt(point, time));
                return true;
            }
            hit = default;
            return false;
        }

        /// <summary>World point at <paramref name="time"/> → the mover's frame (its shapes as given), with the angle frozen at <paramref name="angle"/>.</summary>
        static Vector2 ToFrame(in TerrainMover mover, Vector2 point, float time, float angle) =>
            mover.Pivot + TerrainMover.Rotate(point - mover.Pivot - mover.Velocity * time, -angle);

        /// <summary>The inverse of <see cref="ToFrame"/>.</summary>
        static Vector2 FromFrame(in TerrainMover mover, Vector2 local, float time, float angle) =>
            mover.Pivot + mover.Velocity * time + TerrainMover.Rotate(local - mover.Pivot, angle);

        /// <summary>Farthest distance of the mover's shapes from its pivot (from the bounds' corners; 0 for an empty world).</summary>
        static float Reach(in TerrainMover mover)
        {
            if (!mover.World.TryGetBounds(out Vector2 min, out Vector2 max))
                return 0f;
            Vector2 far = Vector2.Max(Vector2.Abs(min - mover.Pivot), Vector2.Abs(max - mover.Pivot));
            return far.Length();
        }
    }
}
