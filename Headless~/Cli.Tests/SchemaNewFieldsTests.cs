using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using Json.Schema;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// The schema and the CLI agree on the fields of plans, bounces, materials and moving terrain: each mutation of the base
    /// scenario is valid for the schema exactly when the command that reads it (plan for a target, else predict) accepts it.
    /// </summary>
    public sealed class SchemaNewFieldsTests
    {
        static readonly JsonSchema s_Schema =
            JsonSchema.FromText(File.ReadAllText(Path.Combine(TestContext.CurrentContext.TestDirectory, "Schemas", "scenario.schema.json")));

        static bool SchemaValid(string json)
        {
            using (JsonDocument document = JsonDocument.Parse(json))
                return s_Schema.Evaluate(document.RootElement).IsValid;
        }

        static TestCaseData Mutation(string name, string command, params string[] pathsAndValues) =>
            new TestCaseData(command, pathsAndValues).SetName("Schema_" + name + "_AgreesWithCli");

        static IEnumerable<TestCaseData> Mutations()
        {
            const string target = "scenarios[0].target";
            // Accepted by both.
            yield return Mutation("PlanLeastSpeed", "plan", target, @"{""point"": [6, 2]}");
            yield return Mutation("PlanWithoutVelocity", "plan", target, @"{""point"": [6, 2], ""speed"": 9, ""arc"": ""high""}", "scenarios[0].body.velocity", null);
            yield return Mutation("PlanTime", "plan", target, @"{""point"": [6, 2], ""time"": 1}");
            yield return Mutation("PlanApex", "plan", target, @"{""point"": [6, 2], ""apexHeight"": 3}");
            yield return Mutation("Bounces", "predict", "scenarios[0].predictor.bounces", "3");
            yield return Mutation("BodyMaterial", "predict", "scenarios[0].body.restitution", "0.5", "scenarios[0].body.friction", "0");
            yield return Mutation("MovingBox", "predict", "scenarios[0].terrain[1].velocity", "[1, -2]", "scenarios[0].terrain[1].angularVelocity", "30");
            yield return Mutation("EdgeMaterial", "predict", "scenarios[0].terrain[0].friction", "0.1", "scenarios[0].terrain[0].restitution", "0.9");
            // Rejected by both.
            yield return Mutation("PredictWithoutVelocity", "predict", "scenarios[0].body.velocity", null);
            yield return Mutation("TwoConstraints", "plan", target, @"{""point"": [6, 2], ""speed"": 9, ""apexHeight"": 3}");
            yield return Mutation("ArcWithoutSpeed", "plan", target, @"{""point"": [6, 2], ""arc"": ""low""}");
            yield return Mutation("UnknownArc", "plan", target, @"{""point"": [6, 2], ""speed"": 9, ""arc"": ""flat""}");
            yield return Mutation("ZeroSpeed", "plan", target, @"{""point"": [6, 2], ""speed"": 0}");
            yield return Mutation("TimeBeyondWindow", "plan", target, @"{""point"": [6, 2], ""time"": 601}");
            yield return Mutation("TargetWithoutPoint", "plan", target, @"{""time"": 1}");
            yield return Mutation("NegativeBounces", "predict", "scenarios[0].predictor.bounces", "-1");
            yield return Mutation("TooManyBounces", "predict", "scenarios[0].predictor.bounces", "1000");
            yield return Mutation("NegativeFriction", "predict", "scenarios[0].terrain[2].friction", "-0.1");
            yield return Mutation("HugeRestitution", "predict", "scenarios[0].body.restitution", "2e6");
            yield return Mutation("FastMover", "predict", "scenarios[0].terrain[3].velocity", "[2e9, 0]");
            yield return Mutation("SpinningMover", "predict", "scenarios[0].terrain[3].angularVelocity", "40000");
            yield return Mutation("NullBounces", "predict", "scenarios[0].predictor.bounces", "null");
        }

        [TestCaseSource(nameof(Mutations))]
        public void Schema_NewField_SameVerdictAsCli(string command, string[] pathsAndValues)
        {
            string json = ScenarioJson.Valid;
            for (int i = 0; i < pathsAndValues.Length; i += 2) json = ScenarioJson.With(json, pathsAndValues[i], pathsAndValues[i + 1]);

            CliRun run = CliRun.Of(command, TempFiles.Write(json));

            Assert.That(run.ExitCode, Is.EqualTo(0).Or.EqualTo(2), run.Stderr);
            Assert.That(SchemaValid(json), Is.EqualTo(run.ExitCode == 0), "CLI: exit " + run.ExitCode + " " + run.Stderr);
        }

        [Test]
        public void Schema_NewDefaults_AreTheCoreDefaults()
        {
            JsonElement defs = JsonDocument.Parse(File.ReadAllText(Path.Combine(TestContext.CurrentContext.TestDirectory, "Schemas", "scenario.schema.json")))
                .RootElement.GetProperty("$defs");
            JsonElement body = defs.GetProperty("body").GetProperty("properties");
            SurfaceMaterial unity = SurfaceMaterial.Default;

            Assert.That(body.GetProperty("friction").GetProperty("default").GetSingle(), Is.EqualTo(unity.Friction));
            Assert.That(body.GetProperty("restitution").GetProperty("default").GetSingle(), Is.EqualTo(unity.Bounciness));
            Assert.That(defs.GetProperty("predictor").GetProperty("properties").GetProperty("bounces").GetProperty("maximum").GetInt32(),
                Is.EqualTo(BounceSettings.MaxContactsLimit - 1));
        }
    }
}
