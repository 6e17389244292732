using System;
using System.Collections.Generic;
using System.CommandLine;
using System.CommandLine.Parsing;
using System.Globalization;
using System.IO;

namespace Touchdown.Cli
{
    /// <summary>
    /// <c>legs [SCENARIO] [--out FILE] [--frames N]</c>: draws the Landing Legs sample's rig reaching for each scenario's predicted
    /// landing (fixed-step model): N moments before touchdown, touchdown itself and the deepest crouch. Without a file it draws
    /// the built-in flat, slope and step-edge scenes; <c>-</c> reads the file from standard input. Output as for <c>draw</c>: SVG on stdout,
    /// or an .svg/.png file.
    /// </summary>
    internal static class LegsCommand
    {
        public const int DefaultFrames = 3;
        public const int MaxFrames = 8;

        /// <summary>The command's grammar; registered by <see cref="Commands.Build"/>.</summary>
        public static Command Build(CliStreams io)
        {
            Argument<string> scenario = Commands.ScenarioArgument("omit it for the built-in flat, slope and step-edge scenes");
            Option<string> output = Commands.OutputOption();
            var frames = new Option<string>("--frames") { Description = "Moments drawn before touchdown, spread over the rig's 0.25 s lead time (0 to 8, default 3)." };
            var legs = new Command("legs", "Draws the Landing Legs sample's leg pose reaching for each scenario's predicted touchdown.") { scenario, output, frames };
            legs.SetAction(r => Execute(r.GetValue(scenario), r.GetValue(output), ParseFrames(r.GetValue(frames)), io));
            return legs;
        }

        public static int Execute(string file, string output, int frames, CliStreams io)
        {
            FigureOutput.Check(output);
            ScenarioFile scenarios = ScenarioSource.Open(file, io.Stdin, LegScenes.Json, LegScenes.Name);
            FigureOutput.CheckCount(scenarios);
            var scenes = new List<LegScene>(scenarios.Count);
            bool rejected = false;
            foreach (ScenarioEntry entry in scenarios.Entries())
            {
                if (!entry.IsValid)
                {
                    io.Stderr.WriteLine(InputException.OneLine(scenarios.Source) + ": " + entry.Error);
                    rejected = true;
                }
                scenes.Add(LegScene.Compute(entry, frames));
            }
            string svg = LegsFigure.Render(scenes, scenarios.Source);
            FigureOutput.Write(svg, output, scenes.Count, io.Stdout);
            return rejected ? Program.ExitBadInput : Program.ExitOk;
        }

        static int ParseFrames(string text)
        {
            if (text == null)
                return DefaultFrames;
            if (!int.TryParse(text, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n) || n < 0 || n > MaxFrames)
                throw new InputException("--frames", "expected an integer in [0, " + MaxFrames + "], got \"" + text + "\"");
            return n;
        }
    }
}
