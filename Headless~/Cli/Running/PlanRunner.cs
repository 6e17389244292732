using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Plans a scenario's jump with <see cref="JumpPlanner"/> (same settings, probe and casters as <c>predict</c>), then predicts
    /// the velocity it returns, so the result carries exactly what <c>predict</c> says of that launch.
    /// </summary>
    internal static class PlanRunner
    {
        public static ModelRun Run(ScenarioEntry entry, MotionModel model, RunOptions options, bool keepPath)
        {
            Scenario s = entry.Scenario;
            PredictionSettings settings = PredictionRunner.SettingsFor(s, model, options);
            LaunchState launch = PredictionRunner.LaunchFor(s, Vector2.Zero);
            MovingTerrainCaster<ReferenceCaster> caster = entry.World.Caster(s.Body.Shape);
            JumpPlan plan = JumpPlanner.Plan(launch, s.Target.Point, s.Target.Constraint, settings, ref caster);
            ModelRun run = PredictionRunner.Run(entry, model, options, keepPath, plan.Velocity);
            run.Plan = plan;
            if (keepPath && plan.Status == JumpPlanStatus.Blocked) run.BlockedPath = ThroughBlock(s, settings, plan);
            return run;
        }

        /// <summary>
        /// The blocked arc as it would fly with nothing in the way, from the step before the blocking contact to the sample
        /// nearest the target: the part the obstacle cuts off.
        /// </summary>
        static Vector2[] ThroughBlock(Scenario s, in PredictionSettings settings, in JumpPlan plan)
        {
            var empty = new ReferenceCaster(new ReferenceWorld(), s.Body.Shape);
            var path = new Vector2[settings.EffectiveSteps + 2];
            LandingSolver.Predict(PredictionRunner.LaunchFor(s, plan.Velocity), settings, ref empty, path, out int count, out _);
            int from = System.Math.Max(0, System.Math.Min(plan.Landing.Step - 1, count - 1));
            int nearest = from;
            for (int i = from; i < count; i++)
                if (Vector2.Distance(path[i], s.Target.Point) < Vector2.Distance(path[nearest], s.Target.Point)) nearest = i;
            int first = from + 1, n = System.Math.Max(0, nearest - first + 1);
            var part = new Vector2[n + 1];
            part[0] = plan.Landing.CenterOfMass;
            System.Array.Copy(path, first, part, 1, n);
            return part;
        }
    }
}
