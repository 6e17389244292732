using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Wraps a Physics2D caster so moving platforms (<see cref="PlatformMotion"/>, and Kinematic Rigidbody2D bodies moving by
    /// their velocity) are cast where they will be: a static sweep skips them, then each mover is swept in its own frame, the
    /// segment shifted by −u·t (exact for a constant velocity u, as for the core's <see cref="MovingTerrainCaster{TStatic}"/>),
    /// and the earliest hit wins. Conservative sweeps grow by |u|·Δt and report fraction 0. Rotation is not followed. Each mover
    /// sweep is one more inner cast than the core asked for; the context counts them (<see cref="PhysicsCastContext.MoverCasts"/>).
    /// </summary>
    /// <typeparam name="TInner">The Physics2D caster over the same <see cref="PhysicsCastContext"/>.</typeparam>
    internal struct MovingPlatformCaster<TInner> : ISegmentCaster, ISurfaceMotion
        where TInner : ISegmentCaster
    {
        TInner m_Inner;
        readonly PhysicsCastContext m_Context;

        /// <summary>Wraps <paramref name="inner"/>; call after <see cref="PhysicsCastContext.Begin"/> (it reads the enabled platforms now).</summary>
        /// <param name="inner">The caster to wrap.</param>
        /// <param name="context">The context <paramref name="inner"/> casts through; null leaves the inner caster alone.</param>
        public MovingPlatformCaster(TInner inner, PhysicsCastContext context)
        {
            m_Inner = inner;
            m_Context = context;
            context?.BeginMotion();
        }

        /// <inheritdoc />
        public bool SupportsProbe => m_Inner.SupportsProbe;

        /// <inheritdoc />
        public bool Cast(in SweepQuery query, out CastHit hit)
        {
            if (m_Context == null)
                return m_Inner.Cast(query, out hit);
            m_Context.SweepOnly(-1);
            bool any = m_Inner.Cast(query, out hit); // also meets (and registers) kinematic movers where they are now
            for (int i = 0; i < m_Context.MoverCount; i++)
            {
                if (SweepMover(i, query, out CastHit moving) && (!any || moving.Fraction < hit.Fraction))
                {
                    hit = moving;
                    any = true;
                }
            }
            m_Context.SweepOnly(-1);
            return any;
        }

        /// <summary>The velocity of the mover behind <paramref name="surfaceId"/>; zero for anything else.</summary>
        /// <param name="surfaceId">A surface id from this prediction.</param>
        /// <param name="point">Ignored (movers only translate).</param>
        /// <param name="time">Ignored (constant velocity).</param>
        /// <returns>The surface velocity (world units per second).</returns>
        public Vector2 GetSurfaceVelocity(int surfaceId, Vector2 point, float time)
        {
            if (m_Context == null)
                return Vector2.Zero;
            int mover = m_Context.MoverOf(m_Context.FindCollider(surfaceId));
            return mover >= 0 ? m_Context.MoverVelocity(mover).ToNumerics() : Vector2.Zero;
        }

        bool SweepMover(int index, in SweepQuery query, out CastHit hit)
        {
            Vector2 u = m_Context.MoverVelocity(index).ToNumerics();
            float t0 = query.StartTime, t1 = query.EndTime;
            Vector2 start = query.Start - u * t0, end = query.End - u * t1;
            float inflation = query.Conservative ? query.Inflation + u.Length() * System.Math.Abs(t1 - t0) * 1.0001f + 1e-6f : query.Inflation;
            m_Context.SweepOnly(index);
            m_Context.CountMoverCast();
            if (!m_Inner.Cast(new SweepQuery(start, end, inflation, query.Conservative, t0, t1), out CastHit local))
            {
                hit = default;
                return false;
            }
            float fraction = query.Conservative ? 0f : local.Fraction;
            float time = t0 + fraction * (t1 - t0);
            Vector2 centroid = query.Conservative ? query.Start : Vector2.Lerp(query.Start, query.End, fraction);
            hit = new CastHit(local.Point + u * time, local.Normal, centroid, fraction, local.SurfaceId, local.StartedInside, u);
            return true;
        }
    }
}
