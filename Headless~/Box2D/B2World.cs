using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Box2D
{
    /// <summary>A Box2D 2.4.1 <c>b2World</c>, with the contacts that began or ended in the last <see cref="Step"/>.</summary>
    public sealed class B2World : IDisposable
    {
        /// <summary>Unity's default velocity iterations (<c>Physics2D.velocityIterations</c>).</summary>
        public const int DefaultVelocityIterations = 8;
        /// <summary>Unity's default position iterations (<c>Physics2D.positionIterations</c>).</summary>
        public const int DefaultPositionIterations = 3;
        /// <summary>Box2D's compiled-in per-step translation cap, <c>b2_maxTranslation</c> (m per step).</summary>
        public const float MaxTranslationPerStep = 2f;

        IntPtr m_Handle;
        Native.PreSolveFilter m_PreSolve; // kept alive while native code holds it
        Native.ContactEvent[] m_Events = new Native.ContactEvent[64];
        int m_EventCount;

        /// <summary>Creates a world with <paramref name="gravity"/> (m/s²); continuous physics on, as Box2D's default.</summary>
        public B2World(Vector2 gravity)
        {
            Box2DLibrary.Require();
            m_Handle = Native.td_world_create(gravity.X, gravity.Y);
        }

        /// <summary>The native <c>b2World*</c>.</summary>
        public IntPtr Handle => m_Handle != IntPtr.Zero ? m_Handle : throw new ObjectDisposedException(nameof(B2World));

        /// <summary>Steps taken so far.</summary>
        public int StepCount { get; private set; }

        /// <summary>Sets gravity (m/s²).</summary>
        public void SetGravity(Vector2 gravity) => Native.td_world_set_gravity(Handle, gravity.X, gravity.Y);

        /// <summary>Continuous collision (the TOI phase) on or off (<c>b2World::SetContinuousPhysics</c>).</summary>
        public void SetContinuous(bool on) => Native.td_world_set_continuous(Handle, on ? 1 : 0);

        /// <summary>Whether bodies may sleep (<c>b2World::SetAllowSleeping</c>).</summary>
        public void SetAllowSleeping(bool on) => Native.td_world_set_allow_sleeping(Handle, on ? 1 : 0);

        /// <summary>
        /// Installs a PreSolve filter (null removes it): called for every non-sensor contact each step; returning 0
        /// disables that contact for the step (as one-way platforms do).
        /// </summary>
        public void SetPreSolve(Native.PreSolveFilter filter)
        {
            m_PreSolve = filter;
            Native.td_world_set_presolve(Handle, filter);
        }

        /// <summary>One <c>b2World::Step</c> of <paramref name="dt"/> seconds; then <see cref="Events"/> holds its contact events.</summary>
        public unsafe void Step(float dt, int velocityIterations = DefaultVelocityIterations, int positionIterations = DefaultPositionIterations)
        {
            Native.td_world_step(Handle, dt, velocityIterations, positionIterations);
            StepCount++;
            fixed (Native.ContactEvent* p = m_Events)
                m_EventCount = Native.td_world_events(Handle, p, m_Events.Length);
            if (m_EventCount > m_Events.Length)
            {
                m_Events = new Native.ContactEvent[m_EventCount * 2];
                fixed (Native.ContactEvent* p = m_Events)
                    m_EventCount = Native.td_world_events(Handle, p, m_Events.Length);
            }
        }

        /// <summary>BeginContact/EndContact events of the last step, in the order Box2D called them.</summary>
        public ReadOnlySpan<Native.ContactEvent> Events => new ReadOnlySpan<Native.ContactEvent>(m_Events, 0, m_EventCount);

        /// <summary>Creates a body of <paramref name="type"/> at <paramref name="position"/>, <paramref name="angle"/> radians.</summary>
        public B2Body CreateBody(B2BodyType type, Vector2 position, float angle = 0f, long userId = 0) =>
            new B2Body(Native.td_body_create(Handle, (int)type, position.X, position.Y, angle, userId));

        /// <summary>
        /// Every fixture the segment from <paramref name="from"/> to <paramref name="to"/> crosses (<c>b2World::RayCast</c>,
        /// unclipped), nearest first, into <paramref name="hits"/>; returns how many there were (may exceed the span).
        /// Box2D reports nothing for a segment that starts inside a polygon or circle.
        /// </summary>
        public unsafe int RayCast(Vector2 from, Vector2 to, Span<Native.RayHit> hits)
        {
            fixed (Native.RayHit* p = hits)
                return Native.td_world_raycast(Handle, from.X, from.Y, to.X, to.Y, p, hits.Length);
        }

        /// <summary>
        /// Fixtures whose broad-phase (fat) boxes overlap the box, as <c>b2World::QueryAABB</c> reports them but each fixture
        /// once (a chain's children report it only the first time); returns how many (may exceed the span). No allocation.
        /// </summary>
        public unsafe int QueryAabb(Vector2 lower, Vector2 upper, Span<IntPtr> fixtures)
        {
            fixed (IntPtr* p = fixtures)
                return Native.td_world_query_aabb(Handle, lower.X, lower.Y, upper.X, upper.Y, p, fixtures.Length);
        }

        /// <summary>
        /// Sweeps a convex probe through the world in one native call (<c>td_world_sweep</c>): the broad phase over the swept
        /// box, then <c>b2ShapeCast</c> against each fixture child the sweep may reach, nearest entry first, stopping once no
        /// later one can beat the best contact. The probe touches a fixture when their cores come within
        /// σ = max(0.01, radius + <paramref name="inflation"/>) (a skinned edge or polygon against the probe's radius). A
        /// probe that starts within σ of a core is reported at fraction 0 with <see cref="Native.SweepHit.StartedInside"/>
        /// set; an exact sweep reports it only when the motion goes into the fixture. Ties go to the lower fixture user id.
        /// Returns false with a default hit for non-finite input. Not for a bare point (use <see cref="RayCast"/>).
        /// </summary>
        /// <param name="probe">The probe's core points in probe space (1 to 8: a circle, capsule or polygon) and its radius (world units, ≥ 0).</param>
        /// <param name="start">Where the probe's origin starts (world units).</param>
        /// <param name="end">Where it ends.</param>
        /// <param name="inflation">Added to the probe's radius (world units; negative counts as 0).</param>
        /// <param name="conservative">True: a contact no later than the first touch (within <c>b2ShapeCast</c>'s 2.5 mm tolerance of σ); false: advanced to σ with <c>b2Distance</c>.</param>
        /// <param name="hit">The first contact: point on the fixture's core, normal towards the probe, fraction of the translation in [0, 1], user id.</param>
        /// <param name="maskBits">Fixtures whose filter category shares no bit with this are skipped.</param>
        /// <returns>True when the probe touches a fixture within the sweep.</returns>
        public bool Sweep(in Native.Proxy probe, Vector2 start, Vector2 end, float inflation, bool conservative, out Native.SweepHit hit, ushort maskBits = 0xFFFF)
        {
            var input = new Native.SweepInput
            {
                StartX = start.X, StartY = start.Y, EndX = end.X, EndY = end.Y, Inflation = inflation,
                Conservative = conservative ? 1 : 0, MaskBits = maskBits,
            };
            return Native.td_world_sweep(Handle, probe, input, out hit) != 0;
        }

        /// <summary>Fixtures overlapping the box as wrappers (allocates; for tests).</summary>
        public List<B2Fixture> QueryAabb(Vector2 lower, Vector2 upper)
        {
            var buffer = new IntPtr[256];
            int n = QueryAabb(lower, upper, buffer);
            if (n > buffer.Length)
            {
                buffer = new IntPtr[n];
                n = QueryAabb(lower, upper, buffer);
            }
            var list = new List<B2Fixture>(n);
            for (int i = 0; i < n; i++) list.Add(new B2Fixture(buffer[i]));
            return list;
        }

        /// <summary>Destroys the world and everything in it.</summary>
        public void Dispose()
        {
            if (m_Handle == IntPtr.Zero) return;
            Native.td_world_destroy(m_Handle);
            m_Handle = IntPtr.Zero;
            GC.SuppressFinalize(this);
        }

        /// <summary>Frees the native world if <see cref="Dispose"/> was not called.</summary>
        ~B2World()
        {
            if (m_Handle != IntPtr.Zero) Native.td_world_destroy(m_Handle);
        }
    }
}
