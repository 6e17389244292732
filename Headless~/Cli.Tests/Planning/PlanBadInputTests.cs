using System.Collections.Generic;
using System.Text.Json;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// Bad plan input: exit 2, one line on stderr naming the file and the JSON path, and a <c>rejected</c> result in the
    /// scenario's place; the scenario-format fields for bounces and moving terrain are checked the same way.
    /// </summary>
    public sealed class PlanBadInputTests
    {
        static string Plan(string target) => ScenarioJson.With("scenarios[0].target", target);

        static TestCaseData Case(string name, string json, string path, string problem) =>
            new TestCaseData(json, path, problem).SetName("Plan_" + name + "_OneLineNamingThePath");

        static IEnumerable<TestCaseData> Cases()
        {
            yield return Case("NoTarget", ScenarioJson.Valid, "scenarios[0].target", "missing required field (plan needs a target");
            yield return Case("TargetWithoutPoint", Plan(@"{""speed"": 5}"), "scenarios[0].target.point", "missing required field");
            yield return Case("TwoConstraints", Plan(@"{""point"": [6, 2], ""speed"": 5, ""time"": 1}"), "scenarios[0].target",
                "expected at most one of speed, time and apexHeight, got 2");
            yield return Case("ArcWithoutSpeed", Plan(@"{""point"": [6, 2], ""arc"": ""high""}"), "scenarios[0].target.arc", "only a fixed speed has two arcs");
            yield return Case("UnknownArc", Plan(@"{""point"": [6, 2], ""speed"": 5, ""arc"": ""middle""}"), "scenarios[0].target.arc",
                "expected \"low\" or \"high\", got \"middle\"");
            yield return Case("NegativeSpeed", Plan(@"{""point"": [6, 2], ""speed"": -5}"), "scenarios[0].target.speed", "expected a positive number, got -5");
            yield return Case("ZeroTime", Plan(@"{""point"": [6, 2], ""time"": 0}"), "scenarios[0].target.time", "expected a positive duration");
            yield return Case("ZeroApex", Plan(@"{""point"": [6, 2], ""apexHeight"": 0}"), "scenarios[0].target.apexHeight", "expected a positive number, got 0");
            yield return Case("PointBeyondCasters", Plan(@"{""point"": [6, 1e30]}"), "scenarios[0].target.point[1]", "expected a coordinate within");
            yield return Case("MisspeltField", Plan(@"{""point"": [6, 2], ""apex"": 2}"), "scenarios[0].target.apex", "unknown field");
        }

        [TestCaseSource(nameof(Cases))]
        public void Plan_BadTarget(string json, string path, string problem)
        {
            string file = TempFiles.Write(json);

            CliRun run = CliRun.Of("plan", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            Assert.That(run.ErrorLines[0], Does.StartWith(file + ": " + path + ": "));
            Assert.That(run.ErrorLines[0], Does.Contain(problem));
            JsonElement result = PlanScene.First(run);
            Assert.That(result.GetProperty("status").GetString(), Is.EqualTo("rejected"));
            Assert.That(result.GetProperty("velocity").ValueKind, Is.EqualTo(JsonValueKind.Null));
        }

        [Test]
        public void Plan_IgnoresBodyVelocity_PredictNeedsIt()
        {
            string json = ScenarioJson.With(Plan(@"{""point"": [6, 2]}"), "scenarios[0].body.velocity", null);
            string file = TempFiles.Write(json);

            CliRun plan = CliRun.Of("plan", file);
            CliRun predict = CliRun.Of("predict", file);

            Assert.That(plan.ExitCode, Is.EqualTo(0), plan.Stderr);
            Assert.That(predict.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(predict.ErrorLines, file, "scenarios[0].body.velocity", "missing", "plan", "\"base\"");
        }

        [Test]
        public void Plan_OneBadScenarioAmongGood_OthersPlannedInOrder()
        {
            string good = @"{""name"": ""g"", ""gravity"": [0, -9.81], ""fixedDeltaTime"": 0.02, ""body"": {""position"": [0, 0], ""shape"": {""type"": ""point""}},
              ""terrain"": [{""type"": ""edge-chain"", ""points"": [[0, -1], [9, -1]]}], ""target"": {""point"": [4, -1]}, ""predictor"": {""timeStep"": 0.05, ""maxSteps"": 500}}";
            string file = TempFiles.Write(@"{""scenarios"": [" + good + ", " + good.Replace(@"""target"": {""point"": [4, -1]}, ", "") + ", " + good + "]}");

            CliRun run = CliRun.Of("plan", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            JsonElement results = run.Json.GetProperty("results");
            Assert.That(results.GetArrayLength(), Is.EqualTo(3));
            Assert.That(results[0].GetProperty("status").GetString(), Is.EqualTo("found"));
            Assert.That(results[1].GetProperty("status").GetString(), Is.EqualTo("rejected"));
            Assert.That(results[2].GetProperty("status").GetString(), Is.EqualTo("found"));
            Assert.That(results[2].GetProperty("index").GetInt32(), Is.EqualTo(2));
        }

        [Test]
        public void Plan_NoFile_OneLineSayingItNeedsOne()
        {
            CliRun run = CliRun.Of("plan");

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1));
            Assert.That(run.ErrorLines[0], Does.StartWith("plan: needs a scenario file whose scenarios have a target"));
        }

        [Test]
        public void Plan_BadModel_ExitTwo()
        {
            CliRun run = CliRun.Of("plan", TempFiles.Write(Plan(@"{""point"": [6, 2]}")), "--model", "guess");

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, "--model", "fixed-step", "analytic", "paper", "\"guess\"");
        }

        [Test]
        public void Plan_WallInTheWay_BlockedWithWhatBlocks()
        {
            // A fixed flight time has one arc; from (0, 0) to (6, 0) in 0.9 s it is at y ≈ 1 where it meets the 3 m wall's face x = 2.8.
            string file = TempFiles.Write(@"{""scenarios"": [{""name"": ""wall"", ""gravity"": [0, -9.81], ""fixedDeltaTime"": 0.02,
              ""body"": {""position"": [0, 0.1], ""shape"": {""type"": ""point""}},
              ""terrain"": [{""type"": ""edge-chain"", ""points"": [[-1, 0], [10, 0]]}, {""type"": ""box"", ""center"": [3, 1.5], ""size"": [0.4, 3]}],
              ""target"": {""point"": [6, 0], ""time"": 0.9}, ""predictor"": {""timeStep"": 0.05, ""maxSteps"": 500}}]}");

            CliRun run = CliRun.Of("plan", file);

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            JsonElement result = PlanScene.First(run);
            Assert.That(result.GetProperty("status").GetString(), Is.EqualTo("blocked"), run.Stdout);
            JsonElement landing = result.GetProperty("landing");
            Assert.That(landing.GetProperty("terrainIndex").GetInt32(), Is.EqualTo(1));
            Assert.That(landing.GetProperty("surface").GetString(), Is.EqualTo("wall"));
            Assert.That(landing.GetProperty("point")[0].GetSingle(), Is.EqualTo(2.8f).Within(1e-4f));
        }
    }
}
