using System;
using System.Numerics;

namespace Touchdown.Tests
{
    /// <summary>
    /// The plain per-step loop the block search must equal: integrate one step, cast that step's segment with the skin,
    /// and on a hit apply Box2D's registration rule step by step (how-it-works.md): continuous collision registers the
    /// step whose sweep gets below T − tolerance from a surface, or that a caster following Box2D's time-of-impact solver
    /// stops (the time-of-impact question, <see cref="SweepQuery.ImpactTolerance"/>) (T = max(slop, skin − 3·slop), tolerance slop/4, both capped by
    /// the skin), otherwise the next step when the step ends within the skin; discrete collision only the latter.
    /// </summary>
    public static class PerStepLoop
    {
        /// <summary>The registered step (0 for none), the contact (for a TOI, the sweep's hit at separation T) and the casts counted, one segment at a time.</summary>
        public static int FirstContact(SegmentTestWorld world, in LaunchState launch, in PredictionSettings settings, out CastHit hit, out int casts)
        {
            var caster = new SegmentTestCaster(world);
            return FirstContact(ref caster, launch, settings, out hit, out casts);
        }

        /// <summary>The same loop over any caster (e.g. a <see cref="ReferenceCaster"/> with a shaped probe).</summary>
        public static int FirstContact<TCaster>(ref TCaster caster, in LaunchState launch, in PredictionSettings settings, out CastHit hit, out int casts)
            where TCaster : ISegmentCaster
        {
            var integrator = new FixedStepIntegrator(launch, settings);
            var hook = new NoExtraAcceleration();
            double skin = settings.ContactOffset;
            float target = (float)Math.Min(skin, Math.Max(Reference.LinearSlop, skin - 3 * Reference.LinearSlop));
            float tolerance = (float)Math.Min(Reference.LinearSlop / 4, target);
            casts = 0;
            hit = default;
            for (int step = 1; step <= settings.EffectiveSteps; step++)
            {
                Vector2 from = integrator.Position;
                integrator.Step(ref hook);
                Vector2 to = integrator.Position;
                casts++;
                if (!caster.Cast(new SweepQuery(from, to, settings.ContactOffset, false), out hit))
                    continue;
                if (hit.StartedInside)
                    return step;
                casts++;
                if (settings.CollisionDetection == CollisionDetection.Continuous
                    && caster.Cast(SweepQuery.TimeOfImpact(from, to, target - tolerance, tolerance, 0f, 0f), out hit))
                {
                    // Where the TOI phase stops the body: the caster's own stop, or the sweep's contact at T.
                    if (!hit.IsTimeOfImpactStop)
                        caster.Cast(new SweepQuery(from, to, target, false), out hit);
                    return step;
                }
                if (step == settings.EffectiveSteps)
                    return 0;
                casts++;
                if (caster.Cast(new SweepQuery(to, to, settings.ContactOffset, false), out hit))
                    return step + 1;
            }
            hit = default;
            return 0;
        }
    }
}
