using System;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Maps a scenario onto the core's <see cref="LaunchState"/> and <see cref="PredictionSettings"/> and calls
    /// <see cref="LandingSolver"/> (and <see cref="BounceSolver"/> for bounces) with the reference casters over the static
    /// terrain and the movers. Nothing here predicts anything itself.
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

        public static LaunchState LaunchFor(Scenario s) => LaunchFor(s, s.Body.Velocity);

        public static LaunchState LaunchFor(Scenario s, Vector2 velocity) =>
            new LaunchState(s.Body.Position, velocity, s.Gravity, s.Body.GravityScale, s.Body.LinearDamping);

        /// <summary>Predicts <paramref name="entry"/> with <paramref name="model"/>, keeping the path walked (for drawing).</summary>
        public static ModelRun Run(ScenarioEntry entry, MotionModel model, RunOptions options) => Run(entry, model, options, true);

        /// <summary>As <see cref="Run(ScenarioEntry, MotionModel, RunOptions)"/>; without <paramref name="keepPath"/> no path buffer is allocated.</summary>
        public static ModelRun Run(ScenarioEntry entry, MotionModel model, RunOptions options, bool keepPath) =>
            Run(entry, model, options, keepPath, entry.Scenario.Body.Velocity);

        /// <summary>As <see cref="Run(ScenarioEntry, MotionModel, RunOptions, bool)"/> with the launch velocity given (a plan's).</summary>
        public static ModelRun Run(ScenarioEntry entry, MotionModel model, RunOptions options, bool keepPath, Vector2 velocity)
        {
            Scenario s = entry.Scenario;
            PredictionSettings settings = SettingsFor(s, model, options);
            LaunchState launch = LaunchFor(s, velocity);
            MovingTerrainCaster<ReferenceCaster> caster = entry.World.Caster(s.Body.Shape);
            var path = new Vector2[PathCapacity(settings, keepPath)];
            LandingResult result = LandingSolver.Predict(launch, settings, ref caster, path.AsSpan(), out int count, out bool truncated);
            var run = new ModelRun
            {
                Model = model,
                Settings = settings,
                Result = result,
                Path = path,
                PathCount = count,
                PathTruncated = truncated,
            };
            if (s.Bounces > 0) run.Bounces = Bounce(entry, launch, settings, keepPath);
            return run;
        }

        static int PathCapacity(in PredictionSettings settings, bool keepPath) =>
            !keepPath ? 0 : settings.Validate() == SettingsProblem.None ? settings.EffectiveSteps + 2 : 2;

        /// <summary>
        /// The contact sequence: <c>bounces</c> + 1 contacts at most, materials per surface, movers' velocities at each contact;
        /// with <paramref name="keepPath"/>, the core's path through every contact, cut into the flights after each bounce.
        /// </summary>
        static BounceRun Bounce(ScenarioEntry entry, in LaunchState launch, in PredictionSettings settings, bool keepPath)
        {
            Scenario s = entry.Scenario;
            BounceSettings bounce = BounceSettings.Default;
            bounce.MaxContacts = s.Bounces + 1;
            bounce.BodyMaterial = s.Body.Material;
            MovingTerrainCaster<ReferenceCaster> caster = entry.World.Caster(s.Body.Shape);
            MovingTerrainCaster<ReferenceCaster> motion = caster;
            var materials = new SurfaceMaterialTable(entry.World.MaterialById, SurfaceMaterial.Default);
            var run = new BounceRun { Contacts = new BounceContact[bounce.MaxContacts] };
            // Each flight writes its start, its steps and its touch: the steps of all flights plus three points per flight.
            var path = new Vector2[keepPath ? PathCapacity(settings, true) + 3 * (bounce.MaxContacts + 1) : 0];
            run.Result = BounceSolver.Predict(launch, settings, bounce, ref caster, ref materials, ref motion, run.Contacts.AsSpan(),
                path.AsSpan(), out int count, out _);
            if (keepPath) AddLegs(run, path, count);
            return run;
        }

        /// <summary>The flight after each contact that bounced: from its touch to the next touch, or to the end of the path.</summary>
        static void AddLegs(BounceRun run, Vector2[] path, int count)
        {
            for (int k = 0; k < run.Result.Count; k++)
            {
                BounceContact c = run.Contacts[k];
                if (!c.Bounced || c.PathIndex < 0) break;
                int end = k + 1 < run.Result.Count && run.Contacts[k + 1].PathIndex >= 0 ? run.Contacts[k + 1].PathIndex : count - 1;
                if (end <= c.PathIndex) break;
                var leg = new Vector2[end - c.PathIndex + 1];
                Array.Copy(path, c.PathIndex, leg, 0, leg.Length);
                run.Legs.Add(leg);
            }
        }
    }
}
