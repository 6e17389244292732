using System;
using System.Numerics;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// The "ghost simulation" reference: what a hidden physics-scene copy of the body does at best. Step Box2D's recurrence
    /// once (<see cref="FixedStepIntegrator"/>), sweep the probe exactly along that step with the contact skin S, and apply
    /// the engine's registration rule (<c>Documentation~/how-it-works.md</c>, "When the engine registers the contact") to
    /// each step that comes within S; repeat until a contact registers. No block casting: one cast per simulated step,
    /// plus at most two for each step that comes within S. Written on its own, not through the solver's code, so the
    /// accuracy mode compares the block search against casting every step under the same rule.
    /// </summary>
    public static class GhostLoop
    {
        /// <summary>Box2D's b2_linearSlop (world units).</summary>
        const float k_Slop = 0.005f;

        /// <summary>Steps until the first contact the engine registers.</summary>
        /// <typeparam name="TCaster">The caster (a struct, never boxed).</typeparam>
        /// <param name="launch">Launch state.</param>
        /// <param name="settings">Supplies h, the skin, the detection mode, the speed cap and the step limit (<see cref="PredictionSettings.EffectiveSteps"/>).</param>
        /// <param name="caster">Sweeps the probe.</param>
        /// <returns>The registered contact (step, time, probe centre, surface); casts = casts issued.</returns>
        public static Outcome Predict<TCaster>(in LaunchState launch, in PredictionSettings settings, ref TCaster caster)
            where TCaster : ISegmentCaster
        {
            var body = new FixedStepIntegrator(launch, settings);
            var hook = new NoExtraAcceleration();
            double h = settings.FixedDeltaTime;
            float skin = settings.ContactOffset;
            bool continuous = settings.CollisionDetection == CollisionDetection.Continuous;
            // TOI target separation T = max(slop, S − 3·slop) (never above S) and its tolerance 0.25·slop (never above T).
            float target = Math.Min(skin, Math.Max(k_Slop, skin - 3f * k_Slop));
            float tolerance = Math.Min(0.25f * k_Slop, target);
            int steps = settings.EffectiveSteps;
            int casts = 0;
            for (int n = 1; n <= steps; n++)
            {
                Vector2 from = body.Position;
                body.Step(ref hook);
                Vector2 to = body.Position;
                double t0 = (n - 1) * h;
                casts++;
                if (!caster.Cast(new SweepQuery(from, to, skin, false, (float)t0, (float)(t0 + h)), out CastHit entry))
                    continue;
                if (entry.StartedInside)
                    return new Outcome(t0 > 0.0, (float)t0, n, from, entry.SurfaceId, casts); // at the launch: StartedInside

                if (continuous)
                {
                    // TOI phase of step n: the sweep gets below T − tolerance → the body stops where the separation is T.
                    casts++;
                    if (caster.Cast(SweepQuery.TimeOfImpact(from, to, target - tolerance, tolerance, (float)t0, (float)(t0 + h)), out CastHit deep))
                    {
                        Vector2 d = to - from;
                        if (deep.IsTimeOfImpactStop) // a caster that follows Box2D's solver reports its stop itself
                            return new Outcome(true, (float)(t0 + deep.Fraction * h), n, from + deep.Fraction * d, deep.SurfaceId, casts);
                        float reached = Math.Clamp(deep.Fraction, 0f, 1f);
                        float earliest = Math.Clamp(entry.Fraction, 0f, reached);
                        float closing = -Vector2.Dot(deep.Normal, d); // separation lost per unit fraction
                        float s = closing > 0f ? Math.Max(earliest, reached - tolerance / closing) : reached;
                        return new Outcome(true, (float)(t0 + s * h), n, from + s * d, deep.SurfaceId, casts);
                    }
                }

                // Collide phase of step n + 1: registered if the pose x_n lies within S.
                if (n + 1 > steps)
                    break;
                casts++;
                if (caster.Cast(new SweepQuery(to, to, skin, false, (float)(t0 + h), (float)(t0 + h)), out CastHit pose))
                    return new Outcome(true, (float)(t0 + h), n + 1, to, pose.SurfaceId, casts);
                // Passed within S without registering: go on.
            }
            return new Outcome(false, 0f, 0, default, 0, casts);
        }
    }
}
