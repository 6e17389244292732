using System;

namespace Touchdown
{
    /// <summary>
    /// An engine-free <see cref="ISegmentCaster"/> over a <see cref="ReferenceWorld"/>: sweeps a point, circle, box or capsule
    /// (grown by each query's <see cref="SweepQuery.Inflation"/>) exactly, with the rules of <see cref="SweepQuery"/>:
    /// in exact mode the earliest contact whose normal opposes the motion, one-sided chains only from their front, a shape the
    /// probe starts touching reported (fraction 0, <see cref="CastHit.StartedInside"/>) only when the motion goes into it;
    /// in conservative mode any contact. Casts never allocate or throw; several threads may share one world.
    /// Used by the tests, the headless tools and the benchmarks, and to predict against your own geometry without physics.
    /// </summary>
    public struct ReferenceCaster : ISegmentCaster
    {
        readonly ReferenceWorld m_World;
        readonly ProbeCore m_Core;

        /// <summary>Creates a caster that sweeps <paramref name="probe"/> through <paramref name="world"/>.</summary>
        /// <param name="world">The geometry; shapes added later are seen by later casts.</param>
        /// <param name="probe">The body swept along each query, centred on the path point.</param>
        /// <exception cref="ArgumentNullException">When <paramref name="world"/> is null.</exception>
        public ReferenceCaster(ReferenceWorld world, ProbeShape probe)
        {
            m_World = world ?? throw new ArgumentNullException(nameof(world));
            m_Core = probe.IsValid ? ProbeCore.From(probe) : default;
            Probe = probe;
        }

        /// <summary>The world this caster sweeps through (null for a default-constructed caster).</summary>
        public readonly ReferenceWorld World => m_World;

        /// <summary>The body swept along each query.</summary>
        public ProbeShape Probe { get; }

        /// <summary>True for every valid probe (<see cref="ProbeShape.IsValid"/>); false for an invalid one and for a default-constructed caster, which has no world.</summary>
        public readonly bool SupportsProbe => m_World != null && Probe.IsValid;

        /// <summary>
        /// Sweeps the probe from <see cref="SweepQuery.Start"/> to <see cref="SweepQuery.End"/>. Returns false, without throwing,
        /// for a caster without a world or with an invalid probe, non-finite input, coordinates or inflation beyond <see cref="ReferenceWorld.MaxCoordinate"/>,
        /// or when nothing qualifies; a negative inflation counts as 0. A zero-length query reports only a surface the probe
        /// already touches. The first cast after shapes were added builds the world's index (once, without allocating).
        /// </summary>
        /// <param name="query">Start and end of the probe centre (world units), inflation, and exact or conservative mode.</param>
        /// <param name="hit">The earliest qualifying contact; default when the method returns false.</param>
        /// <returns>True when something qualifying lies along the sweep (at a fraction in [0, 1]).</returns>
        public readonly bool Cast(in SweepQuery query, out CastHit hit)
        {
            if (!SupportsProbe)
            {
                hit = default;
                return false;
            }

            return ReferenceQuery.Cast(m_World, m_Core, query, out hit);
        }
    }
}
