using System;
using System.CommandLine;
using System.CommandLine.Parsing;

namespace Touchdown.Cli
{
    /// <summary>The command-line grammar (System.CommandLine); each action hands its raw values to a command class.</summary>
    internal static class Commands
    {
        /// <summary>The commands, in the order the help lists them.</summary>
        public static readonly string[] Names = { "predict", "plan", "draw", "legs" };

        public static RootCommand Build(CliStreams io)
        {
            var root = new RootCommand("Touchdown headless CLI: predicts where and when a 2D body in flight lands, using the package's "
                + "engine-free core and reference casters. With no SCENARIO file, a built-in demo scene is used; - reads it from standard input.");

            Argument<string> scenario = ScenarioArgument("omit it for the built-in demo scene");
            var model = new Option<string>("--model", "-m") { Description = "Motion model: fixed-step (default; replays Unity's physics), analytic or paper." };
            var step = new Option<string>("--step") { Description = "Seconds; replaces the model's step (fixedDeltaTime for fixed-step, predictor.timeStep otherwise)." };
            var maxSteps = new Option<string>("--max-steps") { Description = "Replaces predictor.maxSteps." };
            var predict = new Command("predict", "Prints each scenario's landing as JSON on stdout.") { scenario, model, step, maxSteps };
            predict.SetAction(r => PredictCommand.Execute(
                r.GetValue(scenario), r.GetValue(model), RunOptionParser.Parse(r.GetValue(step), r.GetValue(maxSteps)), io));
            root.Add(predict);

            Argument<string> planScenario = ScenarioArgument("required: plan needs scenarios with a target");
            var planModel = new Option<string>("--model", "-m") { Description = "Motion model: fixed-step (default; replays Unity's physics), analytic or paper." };
            var planStep = new Option<string>("--step") { Description = "Seconds; replaces the model's step (fixedDeltaTime for fixed-step, predictor.timeStep otherwise)." };
            var planMaxSteps = new Option<string>("--max-steps") { Description = "Replaces predictor.maxSteps." };
            var plan = new Command("plan", "Prints, for each scenario's target, the launch velocity that lands on it (JSON on stdout).")
                { planScenario, planModel, planStep, planMaxSteps };
            plan.SetAction(r => PlanCommand.Execute(
                r.GetValue(planScenario), r.GetValue(planModel), RunOptionParser.Parse(r.GetValue(planStep), r.GetValue(planMaxSteps)), io));
            root.Add(plan);

            Argument<string> drawScenario = ScenarioArgument("omit it for the built-in demo scene");
            Option<string> output = OutputOption();
            var drawStep = new Option<string>("--step") { Description = "Seconds; replaces the step of every model drawn." };
            var drawMaxSteps = new Option<string>("--max-steps") { Description = "Replaces predictor.maxSteps." };
            var draw = new Command("draw", "Draws each scenario's terrain and the arcs of all three models.") { drawScenario, output, drawStep, drawMaxSteps };
            draw.SetAction(r => DrawCommand.Execute(
                r.GetValue(drawScenario), r.GetValue(output), RunOptionParser.Parse(r.GetValue(drawStep), r.GetValue(drawMaxSteps)), io));
            root.Add(draw);
            root.Add(LegsCommand.Build(io));
            // System.CommandLine's own --version prints the entry assembly's version (a test host's, in-process): print ours.
            for (int i = root.Options.Count - 1; i >= 0; i--)
                if (root.Options[i] is VersionOption) root.Options.RemoveAt(i);
            var version = new Option<bool>("--version") { Description = "Prints the package version." };
            root.Add(version);
            root.SetAction(r =>
            {
                if (r.GetValue(version))
                {
                    io.Stdout.WriteLine(Version);
                    return Program.ExitOk;
                }
                io.Stdout.WriteLine(root.Description);
                io.Stdout.WriteLine();
                io.Stdout.WriteLine("Commands:");
                foreach (Command c in root.Subcommands) io.Stdout.WriteLine("  " + c.Name.PadRight(9) + c.Description);
                io.Stdout.WriteLine();
                io.Stdout.WriteLine("Run with a command and --help for its options, e.g. draw --help.");
                return Program.ExitOk;
            });
            return root;
        }

        /// <summary>The package version (package.json's, which the build stamps on this assembly).</summary>
        public static string Version =>
            ((System.Reflection.AssemblyInformationalVersionAttribute)Attribute.GetCustomAttribute(typeof(Commands).Assembly,
                typeof(System.Reflection.AssemblyInformationalVersionAttribute))).InformationalVersion;

        /// <summary>The <c>SCENARIO</c> argument every command takes.</summary>
        public static Argument<string> ScenarioArgument(string whenOmitted)
        {
            var scenario = new Argument<string>("SCENARIO")
            {
                Description = "Scenario file (JSON, see Documentation~/scenario-format.md), or - for standard input; " + whenOmitted + ".",
                Arity = ArgumentArity.ZeroOrOne,
            };
            scenario.Validators.Add(RejectOptionLikeFile);
            return scenario;
        }

        /// <summary>The <c>--out</c> option of the drawing commands.</summary>
        public static Option<string> OutputOption() =>
            new Option<string>("--out", "-o") { Description = "Output file ending in .svg or .png. Omit it to write SVG to stdout." };

        /// <summary>System.CommandLine hands an unknown option such as <c>--colour</c> to the file argument; name it as an option instead.</summary>
        static void RejectOptionLikeFile(ArgumentResult result)
        {
            string value = result.GetValueOrDefault<string>();
            if (value != null && value != ScenarioSource.StandardInput && value.StartsWith("-", StringComparison.Ordinal))
                result.AddError(value + ": unknown option" + Suggestion.For(value, OptionNames(result)));
        }

        static System.Collections.Generic.List<string> OptionNames(ArgumentResult result)
        {
            var names = new System.Collections.Generic.List<string>();
            if (result.Parent is CommandResult command)
            {
                foreach (Option option in command.Command.Options)
                {
                    names.Add(option.Name);
                    foreach (string alias in option.Aliases) names.Add(alias);
                }
            }
            return names;
        }
    }
}
