using System.Text.Json;

namespace Touchdown.Cli
{
    internal sealed partial class PredictionJson
    {
        /// <summary>
        /// Writes one scenario's plan: <c>index</c>, <c>name</c>, <c>model</c>, <c>status</c>, <c>velocity</c> (the plan's, the
        /// blocked arc's or the last arc tried; null when none was), <c>arc</c> (fixed speed only), <c>miss</c>, <c>landing</c> (the
        /// <c>predict</c> fields for that velocity, or null), <c>casts</c> and <c>iterations</c>. <paramref name="run"/> is null
        /// when the scenario was rejected.
        /// </summary>
        public void WritePlan(ScenarioEntry entry, ModelRun run)
        {
            Utf8JsonWriter w = m_Writer;
            w.WriteStartObject();
            WriteName(w, entry);
            if (run == null)
            {
                w.WriteString("status", "rejected");
                w.WriteNull("velocity");
                w.WriteNull("landing");
                w.WriteString("error", entry.Error);
                w.WriteEndObject();
                Flush();
                return;
            }
            JumpPlan plan = run.Plan.Value;
            bool tried = plan.Landing.Status != LandingStatus.None;
            w.WriteString("model", Names.Of(run.Model));
            w.WriteString("status", Names.Of(plan.Status));
            Vector(w, "velocity", plan.Velocity, tried);
            JumpConstraint constraint = entry.Scenario.Target.Constraint;
            if (tried && constraint.Fixed == JumpConstraint.Quantity.Speed) w.WriteString("arc", plan.IsHighArc ? "high" : "low");
            else w.WriteNull("arc");
            Number(w, "miss", plan.Miss, tried);
            if (tried)
            {
                w.WriteStartObject("landing");
                WriteFields(w, entry, run);
                w.WriteEndObject();
            }
            else
                w.WriteNull("landing");
            w.WriteNumber("casts", plan.Casts);
            w.WriteNumber("iterations", plan.Iterations);
            w.WriteEndObject();
            Flush();
        }
    }
}
