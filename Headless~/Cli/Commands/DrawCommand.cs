using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>
    /// <c>draw</c>: runs all three models on every scenario and draws them, one panel per scenario, up to
    /// <see cref="FigureWriter.MaxPanels"/>; later scenarios are checked (a bad one is reported) and counted in the footer.
    /// </summary>
    internal static class DrawCommand
    {
        public static int Execute(string file, string output, RunOptions options, CliStreams io)
        {
            FigureOutput.Check(output);
            ScenarioFile scenarios = ScenarioSource.Open(file, io.Stdin, DemoScene.Json, ScenarioSource.DemoName);
            var panels = new List<ScenePanel>(System.Math.Min(scenarios.Count, FigureWriter.MaxPanels + 1));
            bool rejected = false;
            foreach (ScenarioEntry scenario in scenarios.Entries())
            {
                ScenarioEntry entry = Needs.Velocity(scenario, "draw");
                var panel = new ScenePanel { Entry = entry };
                if (!entry.IsValid)
                {
                    io.Stderr.WriteLine(InputException.OneLine(scenarios.Source) + ": " + entry.Error);
                    rejected = true;
                }
                else if (panels.Count < FigureWriter.MaxPanels)
                {
                    // A scenario with a target is drawn as its plan: each model's planned arc.
                    foreach (MotionModel model in Names.Models)
                        panel.Runs.Add(entry.Scenario.Target != null ? PlanRunner.Run(entry, model, options, true) : PredictionRunner.Run(entry, model, options));
                    // The launch arrow and subtitle of a plan show the default model's planned velocity.
                    if (entry.Scenario.Target != null) entry.Scenario.Body.Velocity = panel.Runs[0].Plan.Value.Velocity;
                }
                else
                {
                    // Beyond the panels a drawing holds, a scenario is checked and counted but not run, and its geometry
                    // is let go, so a long file costs memory for the drawn panels only.
                    entry.Scenario = null;
                    entry.World = null;
                }
                panels.Add(panel);
            }
            string svg = FigureWriter.Render(panels, scenarios.Source);
            FigureOutput.Write(svg, output, System.Math.Min(panels.Count, FigureWriter.MaxPanels), panels.Count, io.Stdout);
            return rejected ? Program.ExitBadInput : Program.ExitOk;
        }
    }
}
