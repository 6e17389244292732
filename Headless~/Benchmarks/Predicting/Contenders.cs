namespace Touchdown.Benchmarks
{
    /// <summary>Settings and one entry point for every <see cref="Contender"/>.</summary>
    public static class Contenders
    {
        /// <summary>Every contender, in table order.</summary>
        public static readonly Contender[] All =
        {
            Contender.Paper_100ms, Contender.Paper_50ms, Contender.Paper_20ms, Contender.Paper_5ms,
            Contender.Analytic, Contender.FixedStep, Contender.Ghost,
        };

        /// <summary>
        /// Defaults (contact skin 0.01, 50 Hz physics, refinement tolerance 0.1 mm) with a search window long enough for
        /// every flight measured here (30 s, no step cap below the package limit).
        /// </summary>
        /// <param name="contender">The contender.</param>
        /// <returns>Its settings.</returns>
        public static PredictionSettings Settings(Contender contender)
        {
            PredictionSettings s = PredictionSettings.Default;
            s.MaxSteps = PredictionLimits.MaxSteps;
            s.MaxTime = 30f;
            switch (contender)
            {
                case Contender.Paper_100ms: s.Model = MotionModel.Paper; s.TimeStep = 0.1f; break;
                case Contender.Paper_50ms: s.Model = MotionModel.Paper; s.TimeStep = 0.05f; break;
                case Contender.Paper_20ms: s.Model = MotionModel.Paper; s.TimeStep = 0.02f; break;
                case Contender.Paper_5ms: s.Model = MotionModel.Paper; s.TimeStep = 0.005f; break;
                case Contender.Analytic: s.Model = MotionModel.Analytic; break;
                default: s.Model = MotionModel.FixedStep; break;
            }
            return s;
        }

        /// <summary>True for the models that follow the closed-form parabola (paper and analytic).</summary>
        /// <param name="contender">The contender.</param>
        /// <returns>False for the fixed-step model and the ghost loop.</returns>
        public static bool IsClosedForm(Contender contender) => contender != Contender.FixedStep && contender != Contender.Ghost;

        /// <summary>Predicts one launch.</summary>
        /// <typeparam name="TCaster">The caster (a struct, never boxed).</typeparam>
        /// <param name="contender">Which predictor.</param>
        /// <param name="settings">Its settings (from <see cref="Settings"/>).</param>
        /// <param name="launch">The launch.</param>
        /// <param name="caster">Sweeps the probe.</param>
        /// <returns>The outcome.</returns>
        public static Outcome Predict<TCaster>(Contender contender, in PredictionSettings settings, in LaunchState launch, ref TCaster caster)
            where TCaster : ISegmentCaster
        {
            if (contender == Contender.Ghost)
                return GhostLoop.Predict(launch, settings, ref caster);
            LandingResult r = LandingSolver.Predict(launch, settings, ref caster);
            return Outcome.From(r);
        }

        /// <summary>
        /// Predicts every launch of <paramref name="work"/> with a plain <see cref="ReferenceCaster"/> (the timed loop of the
        /// benchmarks) and returns the sum of the landing times so the work cannot be optimised away.
        /// </summary>
        /// <param name="contender">Which predictor.</param>
        /// <param name="settings">Its settings.</param>
        /// <param name="work">The launches and scene.</param>
        /// <returns>Sum of the predicted landing times (s).</returns>
        public static float PredictAll(Contender contender, in PredictionSettings settings, Workload work)
        {
            ReferenceCaster caster = work.Caster;
            LaunchState[] launches = work.Launches;
            float sum = 0f;
            if (contender == Contender.Ghost)
            {
                for (int i = 0; i < launches.Length; i++)
                    sum += GhostLoop.Predict(launches[i], settings, ref caster).Time;
            }
            else
            {
                for (int i = 0; i < launches.Length; i++)
                    sum += LandingSolver.Predict(launches[i], settings, ref caster).Time;
            }
            return sum;
        }
    }
}
