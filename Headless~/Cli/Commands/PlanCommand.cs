namespace Touchdown.Cli
{
    /// <summary><c>plan</c>: finds, for every scenario with a <c>target</c>, the launch velocity that lands on it, and prints it as JSON.</summary>
    internal static class PlanCommand
    {
        public static int Execute(string file, string modelName, RunOptions options, CliStreams io)
        {
            MotionModel model = MotionModel.FixedStep;
            if (modelName != null && !Names.TryParseModel(modelName, out model))
                throw new InputException("--model", "expected fixed-step, analytic or paper, got \"" + modelName + "\"");
            // The demo scene has no target: plan needs a file (or standard input).
            if (file == null)
                throw new InputException("plan", "needs a scenario file whose scenarios have a target (e.g. Headless~/Scenarios/jump-planner.json), or - for standard input");
            ScenarioFile scenarios = ScenarioSource.Open(file, io.Stdin, DemoScene.Json, ScenarioSource.DemoName);
            bool rejected = false;
            using (var output = new PredictionJson(io.Stdout, scenarios.Source))
            {
                foreach (ScenarioEntry scenario in scenarios.Entries())
                {
                    ScenarioEntry entry = Needs.Target(scenario);
                    if (!entry.IsValid)
                    {
                        io.Stderr.WriteLine(InputException.OneLine(scenarios.Source) + ": " + entry.Error);
                        rejected = true;
                        output.WritePlan(entry, null);
                        continue;
                    }
                    output.WritePlan(entry, PlanRunner.Run(entry, model, options, false));
                }
            }
            return rejected ? Program.ExitBadInput : Program.ExitOk;
        }
    }
}
