using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using Json.Schema;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// The published scenario schema (Headless~/Schemas/scenario.schema.json, JSON Schema 2020-12) accepts every shipped
    /// scenario file and the built-in scenes, and agrees with the CLI's typed reader on which files are valid.
    /// </summary>
    public sealed class SchemaTests
    {
        static readonly JsonSchema s_Schema = JsonSchema.FromText(File.ReadAllText(SchemaPath()));

        static string SchemaPath() => Path.Combine(TestContext.CurrentContext.TestDirectory, "Schemas", "scenario.schema.json");

        static IEnumerable<TestCaseData> ExampleFiles() =>
            Directory.GetFiles(Path.Combine(TestContext.CurrentContext.TestDirectory, "Scenarios"), "*.json").OrderBy(f => f)
                .Select(f => new TestCaseData(Path.GetFileName(f)).SetName("Schema_" + Path.GetFileNameWithoutExtension(f) + "_Valid"));

        static EvaluationResults Evaluate(string json)
        {
            using (JsonDocument document = JsonDocument.Parse(json, new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip }))
                return s_Schema.Evaluate(document.RootElement, new EvaluationOptions { OutputFormat = OutputFormat.List });
        }

        static string Errors(EvaluationResults results) =>
            string.Join("\n", results.Details.Where(d => d.Errors != null).SelectMany(d => d.Errors.Select(e => d.InstanceLocation + ": " + e.Value)));

        [TestCaseSource(nameof(ExampleFiles))]
        public void Schema_ExampleFile_Valid(string file)
        {
            string text = File.ReadAllText(TempFiles.Example(file));

            EvaluationResults results = Evaluate(text);

            Assert.That(results.IsValid, Is.True, Errors(results));
            Assert.That(JsonDocument.Parse(text).RootElement.GetProperty("$schema").GetString(), Is.EqualTo("../Schemas/scenario.schema.json"),
                "editors find the schema from the file");
        }

        [Test]
        public void Schema_BuiltInScenes_Valid()
        {
            Assert.That(Evaluate(DemoScene.Json).IsValid, Is.True, Errors(Evaluate(DemoScene.Json)));
            Assert.That(Evaluate(LegScenes.Json).IsValid, Is.True, Errors(Evaluate(LegScenes.Json)));
        }

        static TestCaseData Mutation(string name, string path, string rawJson) =>
            new TestCaseData(path, rawJson).SetName("Schema_" + name + "_AgreesWithCli");

        static IEnumerable<TestCaseData> Mutations()
        {
            // Accepted by both.
            yield return Mutation("Unchanged", "scenarios[0].name", "\"base\"");
            yield return Mutation("DiscreteCollision", "scenarios[0].body.collisionDetection", "\"discrete\"");
            yield return Mutation("OptionalFieldsGiven", "scenarios[0].maxGroundAngle", "89");
            yield return Mutation("IntegerWrittenWithExponent", "scenarios[0].predictor.maxSteps", "2e2");
            yield return Mutation("CollinearVertexInPolygon", "scenarios[0].terrain[3].points", "[[18, 0], [19, 0], [20, 0], [19, 1.5]]");
            yield return Mutation("EmptyTerrain", "scenarios[0].terrain", "[]");
            // Rejected by both.
            yield return Mutation("MisspeltField", "scenarios[0].body.velocty", "[1, 2]");
            yield return Mutation("FieldOfOtherShapeType", "scenarios[0].terrain[2].size", "[1, 1]");
            yield return Mutation("MissingBody", "scenarios[0].body", null);
            yield return Mutation("MissingCircleRadius", "scenarios[0].terrain[2].radius", null);
            yield return Mutation("NameIsNumber", "scenarios[0].name", "5");
            yield return Mutation("EmptyName", "scenarios[0].name", "\"\"");
            yield return Mutation("ZeroFixedDeltaTime", "scenarios[0].fixedDeltaTime", "0");
            yield return Mutation("FractionalMaxSteps", "scenarios[0].predictor.maxSteps", "2.5");
            yield return Mutation("ZeroMaxTime", "scenarios[0].predictor.maxTime", "0");
            yield return Mutation("PolygonWithNinePoints", "scenarios[0].terrain[3].points", "[[0,0],[1,0],[2,1],[3,3],[2,5],[1,6],[0,6],[-1,5],[-1,2]]");
            yield return Mutation("UnknownCollisionDetection", "scenarios[0].body.collisionDetection", "\"sometimes\"");
            yield return Mutation("GravityBeyondFloat", "scenarios[0].gravity[0]", "-1e39");
            yield return Mutation("TerrainBeyondCasters", "scenarios[0].terrain[1].center", "[1e30, 0]");
            yield return Mutation("NegativeBodyRadius", "scenarios[0].body.shape", "{\"type\": \"circle\", \"radius\": -1}");
            yield return Mutation("UnknownTerrainType", "scenarios[0].terrain[1].type", "\"hexagon\"");
            yield return Mutation("ThreeComponentVector", "scenarios[0].body.position", "[1, 2, 3]");
            yield return Mutation("NullOptionalField", "scenarios[0].body.gravityScale", "null");
        }

        [TestCaseSource(nameof(Mutations))]
        public void Schema_MutatedScenario_SameVerdictAsCli(string path, string rawJson)
        {
            string json = ScenarioJson.With(path, rawJson);

            bool schemaValid = Evaluate(json).IsValid;
            CliRun run = CliRun.Of("predict", TempFiles.Write(json));

            Assert.That(run.ExitCode, Is.EqualTo(0).Or.EqualTo(2), run.Stderr);
            Assert.That(schemaValid, Is.EqualTo(run.ExitCode == 0), "CLI: exit " + run.ExitCode + " " + run.Stderr);
        }

        [Test]
        public void Schema_Defaults_AreTheCoreDefaults()
        {
            JsonElement defs = JsonDocument.Parse(File.ReadAllText(SchemaPath())).RootElement.GetProperty("$defs");
            JsonElement scenario = defs.GetProperty("scenario").GetProperty("properties");
            JsonElement body = defs.GetProperty("body").GetProperty("properties");
            PredictionSettings core = PredictionSettings.Default;

            Assert.That(scenario.GetProperty("contactOffset").GetProperty("default").GetSingle(), Is.EqualTo(core.ContactOffset));
            Assert.That(scenario.GetProperty("maxTranslationSpeed").GetProperty("default").GetSingle(), Is.EqualTo(core.MaxTranslationSpeed));
            Assert.That(scenario.GetProperty("maxGroundAngle").GetProperty("default").GetSingle(), Is.EqualTo(core.MaxGroundAngle));
            Assert.That(scenario.GetProperty("maxGroundAngle").GetProperty("maximum").GetSingle(), Is.EqualTo(PredictionLimits.MaxGroundAngle));
            Assert.That(scenario.GetProperty("fixedDeltaTime").GetProperty("minimum").GetSingle(), Is.EqualTo(PredictionLimits.MinTimeStep));
            Assert.That(body.GetProperty("collisionDetection").GetProperty("default").GetString(), Is.EqualTo(Names.Of(core.CollisionDetection)));
            Assert.That(defs.GetProperty("predictor").GetProperty("properties").GetProperty("maxSteps").GetProperty("maximum").GetInt32(),
                Is.EqualTo(PredictionLimits.MaxSteps));
        }
    }
}
