using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary><c>draw</c>: runs all three models on every scenario and draws them, one panel per scenario.</summary>
    internal static class DrawCommand
    {
        public static int Execute(string file, string output, RunOptions options, CliStreams io)
        {
            FigureOutput.Check(output);
            ScenarioFile scenarios = ScenarioSource.Open(file, io.Stdin, DemoScene.Json, ScenarioSource.DemoName);
            FigureOutput.CheckCount(scenarios);
            var panels = new List<ScenePanel>(scenarios.Count);
            bool rejected = false;
            foreach (ScenarioEntry entry in scenarios.Entries())
            {
                var panel = new ScenePanel { Entry = entry };
                if (entry.IsValid)
                {
                    foreach (MotionModel model in Names.Models)
                        panel.Runs.Add(PredictionRunner.Run(entry, model, options));
                }
                else
                {
                    io.Stderr.WriteLine(InputException.OneLine(scenarios.Source) + ": " + entry.Error);
                    rejected = true;
                }
                panels.Add(panel);
            }
            string svg = FigureWriter.Render(panels, scenarios.Source);
            FigureOutput.Write(svg, output, panels.Count, io.Stdout);
            return rejected ? Program.ExitBadInput : Program.ExitOk;
        }
    }
}
