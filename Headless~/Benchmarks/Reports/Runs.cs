using System;

namespace Touchdown.Benchmarks
{
    /// <summary>Runs contenders and ground truths over a workload for the deterministic tables.</summary>
    public static class Runs
    {
        /// <summary>Longest flight any truth searches (s); matches <see cref="Contenders.Settings"/>.</summary>
        public const double MaxFlight = 30.0;

        /// <summary>
        /// Predicts every launch through a <see cref="CountingCaster{TCaster}"/> and checks each outcome's reported cast
        /// count against the wrapper's.
        /// </summary>
        /// <param name="contender">Which predictor.</param>
        /// <param name="work">Scene and launches.</param>
        /// <param name="countMismatches">Predictions whose reported casts differ from the casts the wrapper saw.</param>
        /// <returns>One outcome per launch; its Casts is the wrapper's count.</returns>
        public static Outcome[] Predict(Contender contender, Workload work, out int countMismatches)
        {
            PredictionSettings settings = Contenders.Settings(contender);
            var caster = new CountingCaster<ReferenceCaster>(work.Caster);
            var outcomes = new Outcome[work.Launches.Length];
            countMismatches = 0;
            for (int i = 0; i < outcomes.Length; i++)
            {
                caster.Reset();
                Outcome o = Contenders.Predict(contender, settings, work.Launches[i], ref caster);
                if (o.Casts != caster.Casts)
                    countMismatches++;
                outcomes[i] = new Outcome(o.Landed, o.Time, o.Step, o.Body, o.SurfaceId, caster.Casts);
            }
            return outcomes;
        }

        /// <summary>The closed-form parabola's first contact for every launch (point probe, no skin).</summary>
        /// <param name="work">Scene and launches.</param>
        /// <returns>One truth per launch.</returns>
        public static TruthHit[] Parabola(Workload work)
        {
            var hits = new TruthHit[work.Launches.Length];
            for (int i = 0; i < hits.Length; i++)
            {
                LaunchState l = work.Launches[i];
                Vector2d g = new Vector2d((double)l.Gravity.X * l.GravityScale, (double)l.Gravity.Y * l.GravityScale);
                hits[i] = work.Scene.Truth.FirstParabolaHit(Vector2d.From(l.Position), Vector2d.From(l.Velocity), g, MaxFlight);
            }
            return hits;
        }

        /// <summary>The engine's (Box2D recurrence, 50 Hz) registered contact for every launch (<see cref="EngineTruth"/>).</summary>
        /// <param name="work">Scene and launches.</param>
        /// <param name="withSkin">True for the engine's rule with the default contact skin and detection mode (what the fixed-step model predicts); false for the path's geometric touch.</param>
        /// <returns>One truth per launch.</returns>
        public static TruthHit[] Engine(Workload work, bool withSkin)
        {
            PredictionSettings s = Contenders.Settings(Contender.FixedStep);
            double skin = withSkin ? s.ContactOffset : 0.0;
            bool continuous = s.CollisionDetection == CollisionDetection.Continuous;
            int steps = (int)Math.Ceiling(MaxFlight / s.FixedDeltaTime);
            var hits = new TruthHit[work.Launches.Length];
            for (int i = 0; i < hits.Length; i++)
                hits[i] = EngineTruth.Land(work.Scene.Truth, work.Launches[i], s.FixedDeltaTime, skin, continuous, s.MaxTranslationSpeed, steps);
            return hits;
        }
    }
}
