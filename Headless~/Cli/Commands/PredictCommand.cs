using System.IO;

namespace Touchdown.Cli
{
    /// <summary><c>predict</c>: runs one model on every scenario and prints the results as JSON, one scenario at a time.</summary>
    internal static class PredictCommand
    {
        public static int Execute(string file, string modelName, RunOptions options, CliStreams io)
        {
            MotionModel model = MotionModel.FixedStep;
            if (modelName != null && !Names.TryParseModel(modelName, out model))
                throw new InputException("--model", "expected fixed-step, analytic or paper, got \"" + modelName + "\"");
            ScenarioFile scenarios = ScenarioSource.Open(file, io.Stdin, DemoScene.Json, ScenarioSource.DemoName);
            bool rejected = false;
            using (var output = new PredictionJson(io.Stdout, scenarios.Source))
            {
                foreach (ScenarioEntry scenario in scenarios.Entries())
                {
                    ScenarioEntry entry = Needs.Velocity(scenario, "predict");
                    if (!entry.IsValid)
                    {
                        io.Stderr.WriteLine(InputException.OneLine(scenarios.Source) + ": " + entry.Error);
                        rejected = true;
                        output.Write(entry, null);
                        continue;
                    }
                    output.Write(entry, PredictionRunner.Run(entry, model, options, false));
                }
            }
            return rejected ? Program.ExitBadInput : Program.ExitOk;
        }
    }
}
