using System;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Maps a scenario onto the core's <see cref="LaunchState"/> and <see cref="PredictionSettings"/> and calls
    /// <see cref="LandingSolver"/> with a <see cref="ReferenceCaster"/>. Nothing here predicts anything itself.
    /// </summary>
    internal static class PredictionRunner
    {
        public static PredictionSettings SettingsFor(Scenario s, MotionModel model, RunOptions options)
        {
            PredictionSettings settings = PredictionSettings.Default;
            settings.Model = model;
            settings.CollisionDetection = s.Body.CollisionDetection;
            settings.FixedDeltaTime = s.FixedDeltaTime;
            settings.TimeStep = s.TimeStep;
            settings.MaxSteps = options.MaxSteps ?? s.MaxSteps;
            settings.MaxTime = s.MaxTime;
            settings.ContactOffset = s.ContactOffset;
            settings.MaxTranslationSpeed = s.MaxTranslationSpeed;
            settings.MaxGroundAngle = s.MaxGroundAngle;
            if (options.Step.HasValue)
            {
                if (model == MotionModel.FixedStep) settings.FixedDeltaTime = options.Step.Value;
                else settings.TimeStep = options.Step.Value;
            }
            return settings;
        }

        public static LaunchState LaunchFor(Scenario s) =>
            new LaunchState(s.Body.Position, s.Body.Velocity, s.Gravity, s.Body.GravityScale, s.Body.LinearDamping);

        /// <summary>Predicts <paramref name="entry"/> with <paramref name="model"/>, keeping the path walked (for drawing).</summary>
        public static ModelRun Run(ScenarioEntry entry, MotionModel model, RunOptions options) => Run(entry, model, options, true);

        /// <summary>As <see cref="Run(ScenarioEntry, MotionModel, RunOptions)"/>; without <paramref name="keepPath"/> no path buffer is allocated.</summary>
        public static ModelRun Run(ScenarioEntry entry, MotionModel model, RunOptions options, bool keepPath)
        {
            Scenario s = entry.Scenario;
            PredictionSettings settings = SettingsFor(s, model, options);
            LaunchState launch = LaunchFor(s);
            var caster = new ReferenceCaster(entry.World, s.Body.Shape);
            int capacity = !keepPath ? 0 : settings.Validate() == SettingsProblem.None ? settings.EffectiveSteps + 2 : 2;
            var path = new Vector2[capacity];
            LandingResult result = LandingSolver.Predict(launch, settings, ref caster, path.AsSpan(), out int count, out bool truncated);
            return new ModelRun
            {
                Model = model,
                Settings = settings,
                Result = result,
                Path = path,
                PathCount = count,
                PathTruncated = truncated,
            };
        }
    }
}
