using System.Collections.Generic;
using System.IO;
using System.Text.Json;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>Problems with the file as a whole, several bad scenarios in one file, and bad command-line values.</summary>
    public sealed class BadFileTests
    {
        // Each case lists what the line must name after the file (the position, the offending text, the JSON path, what is
        // expected), not its sentence: see ErrorLine.
        static TestCaseData Case(string text, params string[] facts) => new TestCaseData(text, facts);

        static IEnumerable<TestCaseData> FileCases()
        {
            yield return Case("{\"scenarios\": [", "line 1", "column 16", "ends").SetName("Predict_TruncatedJson_EndsEarly");
            yield return Case("{\"scenarios\": [{\"name\": NaN}]}", "line 1", "column 25", "'N'").SetName("Predict_NaNLiteral_MalformedJson");
            yield return Case("{\"scenarios\": [{}],\n}", "line 2", "column 1", "trailing comma").SetName("Predict_TrailingComma_SaysTrailingComma");
            yield return Case("", "empty").SetName("Predict_EmptyFile_SaysEmpty");
            yield return Case(" \r\n\t", "empty").SetName("Predict_BlankFile_SaysEmpty");
            yield return Case("// only a comment", "no JSON value").SetName("Predict_OnlyComment_SaysNoValue");
        }

        [TestCaseSource(nameof(FileCases))]
        public void Predict_FileIsNotJson_ExitTwoNamingFileAndLine(string text, string[] facts)
        {
            string file = TempFiles.Write(text);

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, file, facts);
            Assert.That(run.Stderr, Does.Not.Contain("isFinalBlock").And.Not.Contain("reader options").And.Not.Contain("LineNumber"));
            Assert.That(run.Stdout, Is.Empty, "nothing to report when the file does not parse");
        }

        static IEnumerable<TestCaseData> ShapeCases()
        {
            yield return Case("[]", "{\"scenarios\": [...]}", "array").SetName("Predict_RootIsArray_SaysWhatIsExpected");
            yield return Case("{}", "scenarios", "missing").SetName("Predict_NoScenariosField_Missing");
            yield return Case("{\"scenarios\": []}", "scenarios", "at least one").SetName("Predict_EmptyScenarios_Rejected");
            yield return Case("{\"scenarios\": {}}", "scenarios", "array", "object").SetName("Predict_ScenariosIsObject_WrongType");
            yield return Case("{\"extra\": 1, \"scenarios\": []}", "extra", "unknown field").SetName("Predict_UnknownRootField_Rejected");
            yield return Case("{\"description\": \"a\", \"description\": \"b\", \"scenarios\": []}", "description", "duplicate").SetName("Predict_DuplicateRootField_Rejected");
            yield return Case("{\"$schema\": 3, \"scenarios\": []}", "$schema", "string", "3").SetName("Predict_SchemaNotAString_Rejected");
        }

        [TestCaseSource(nameof(ShapeCases))]
        public void Predict_FileHasNoScenarioList_ExitTwoNamingFileAndPath(string text, string[] facts)
        {
            string file = TempFiles.Write(text);

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, file, facts);
        }

        [Test]
        public void Predict_MissingFile_ExitTwoOneLine()
        {
            string file = TempFiles.NewPath(".json");

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, file, "no such file");
        }

        [Test]
        public void Predict_MiddleScenarioBad_OthersStillReported()
        {
            string good = ScenarioJson.With("scenarios[0].name", "\"first\"");
            JsonDocument doc = JsonDocument.Parse(good);
            string scenario = doc.RootElement.GetProperty("scenarios")[0].GetRawText();
            string bad = scenario.Replace("\"first\"", "\"broken\"").Replace("[4,6]", "[4,\"six\"]");
            string third = scenario.Replace("\"first\"", "\"third\"");
            string file = TempFiles.Write("{\"scenarios\": [" + scenario + "," + bad + "," + third + "]}");

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            ErrorLine.Names(run.ErrorLines[0], file, "scenarios[1].body.velocity[1]", "number", "\"six\"", "\"broken\"");
            JsonElement results = run.Json.GetProperty("results");
            Assert.That(results.GetArrayLength(), Is.EqualTo(3));
            Assert.That(results[0].GetProperty("name").GetString(), Is.EqualTo("first"));
            Assert.That(results[0].GetProperty("status").GetString(), Is.EqualTo("landed"));
            Assert.That(results[1].GetProperty("status").GetString(), Is.EqualTo("rejected"));
            Assert.That(results[1].GetProperty("error").GetString(), Does.StartWith("scenarios[1].body.velocity[1]: "));
            Assert.That(results[2].GetProperty("name").GetString(), Is.EqualTo("third"));
            Assert.That(results[2].GetProperty("status").GetString(), Is.EqualTo("landed"));
        }

        [Test]
        public void Predict_TwoBadScenarios_OneLineEach()
        {
            string a = ScenarioJson.With("scenarios[0].terrain[1].type", "\"hexagon\"");
            string b = ScenarioJson.With("scenarios[0].predictor", null);
            string first = JsonDocument.Parse(a).RootElement.GetProperty("scenarios")[0].GetRawText();
            string second = JsonDocument.Parse(b).RootElement.GetProperty("scenarios")[0].GetRawText();
            string file = TempFiles.Write("{\"scenarios\": [" + first + "," + second + "]}");

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(2), run.Stderr);
            Assert.That(run.ErrorLines[0], Does.StartWith(file + ": scenarios[0].terrain[1].type: unknown terrain type \"hexagon\""));
            Assert.That(run.ErrorLines[1], Does.StartWith(file + ": scenarios[1].predictor: missing required field"));
        }

        [Test]
        public void Draw_OneScenarioBad_OthersStillDrawn()
        {
            string scenario = JsonDocument.Parse(ScenarioJson.With("scenarios[0].name", "\"base\"")).RootElement.GetProperty("scenarios")[0].GetRawText();
            string bad = scenario.Replace("\"base\"", "\"broken\"").Replace("\"radius\":1.5", "\"radius\":-1.5");
            string file = TempFiles.Write("{\"scenarios\": [" + scenario + "," + bad + "]}");
            string output = TempFiles.NewPath(".svg");

            CliRun run = CliRun.Of("draw", file, "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            Assert.That(run.ErrorLines[0], Does.StartWith(file + ": scenarios[1].terrain[2].radius: expected a positive number"));
            string svg = File.ReadAllText(output);
            Assert.That(svg, Does.Contain(">base</text>"));
            Assert.That(svg, Does.Contain("rejected:"));
        }

        static IEnumerable<TestCaseData> OptionCases()
        {
            yield return new TestCaseData(new[] { "predict", "--model", "verlet" }, "--model: expected fixed-step, analytic or paper, got \"verlet\"").SetName("Predict_UnknownModel_ExitTwo");
            yield return new TestCaseData(new[] { "predict", "--step", "0" }, "--step: expected a time step").SetName("Predict_ZeroStep_ExitTwo");
            yield return new TestCaseData(new[] { "predict", "--step", "NaN" }, "--step: expected a time step").SetName("Predict_NaNStep_ExitTwo");
            yield return new TestCaseData(new[] { "predict", "--step", "fast" }, "--step: expected a time step").SetName("Predict_TextStep_ExitTwo");
            yield return new TestCaseData(new[] { "predict", "--max-steps", "0" }, "--max-steps: expected an integer in [1, 100000]").SetName("Predict_ZeroMaxSteps_ExitTwo");
            yield return new TestCaseData(new[] { "predict", "--max-steps", "1.5" }, "--max-steps: expected an integer").SetName("Predict_FractionalMaxSteps_ExitTwo");
            yield return new TestCaseData(new[] { "draw", "--step", "2" }, "--step: expected a time step").SetName("Draw_StepTooLarge_ExitTwo");
            yield return new TestCaseData(new[] { "predict", "--colour", "red" }, "--colour").SetName("Predict_UnknownOption_ExitTwo");
            yield return new TestCaseData(new[] { "predict", "a.json", "b.json" }, "b.json").SetName("Predict_TwoFiles_ExitTwo");
            yield return new TestCaseData(new[] { "fly" }, "fly").SetName("Cli_UnknownCommand_ExitTwo");
        }

        [TestCaseSource(nameof(OptionCases))]
        public void Cli_BadCommandLine_ExitTwoAndSaysWhich(string[] args, string expected)
        {
            CliRun run = CliRun.Of(args);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines.Length, Is.GreaterThanOrEqualTo(1));
            Assert.That(run.Stderr, Does.Contain(expected));
            Assert.That(run.Stderr, Does.Not.Contain("   at "));
        }

        [Test]
        public void Draw_UnwritableOutput_ExitTwo()
        {
            string output = Path.Combine(TempFiles.NewPath(""), "missing-folder", "out.svg");

            CliRun run = CliRun.Of("draw", "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, "--out " + output, "no such folder");
        }
    }
}
