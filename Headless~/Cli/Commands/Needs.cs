namespace Touchdown.Cli
{
    /// <summary>
    /// What a command needs of a valid scenario beyond the format: <c>predict</c> a launch velocity, <c>plan</c> a target.
    /// A scenario lacking it is rejected like any bad scenario, with its JSON path.
    /// </summary>
    internal static class Needs
    {
        /// <summary><paramref name="entry"/>, or it rejected when it has no <c>body.velocity</c>.</summary>
        public static ScenarioEntry Velocity(ScenarioEntry entry, string command)
        {
            if (!entry.IsValid || entry.Scenario.Body.HasVelocity || entry.Scenario.Target != null && command == "draw") return entry;
            return Reject(entry, "body.velocity", "missing required field (" + command + " needs a launch velocity; only plan finds one)");
        }

        /// <summary><paramref name="entry"/>, or it rejected when it has no <c>target</c>.</summary>
        public static ScenarioEntry Target(ScenarioEntry entry)
        {
            if (!entry.IsValid || entry.Scenario.Target != null) return entry;
            return Reject(entry, "target", "missing required field (plan needs a target: {\"point\": [x, y]})");
        }

        static ScenarioEntry Reject(ScenarioEntry entry, string field, string problem)
        {
            string path = JsonPathText.Index("scenarios", entry.Index) + "." + field;
            string name = entry.Name != null ? " (scenario \"" + InputException.OneLine(entry.Name) + "\")" : "";
            return new ScenarioEntry { Index = entry.Index, Name = entry.Name, Error = new InputException(path, problem).Message + name };
        }
    }
}
