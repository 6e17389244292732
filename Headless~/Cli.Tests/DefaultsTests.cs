using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>Optional fields take their documented defaults, and scenario fields and options reach the core's settings.</summary>
    public sealed class DefaultsTests
    {
        const string k_Minimal = @"{""scenarios"": [{
  ""name"": ""minimal"", ""gravity"": [0, -9.81], ""fixedDeltaTime"": 0.02,
  ""body"": {""position"": [0, 2], ""velocity"": [1, 0], ""shape"": {""type"": ""point""}},
  ""terrain"": [
    {""type"": ""edge-chain"", ""points"": [[-1, 0], [5, 0]]},
    {""type"": ""box"", ""center"": [3, 1], ""size"": [1, 1]}
  ],
  ""predictor"": {""timeStep"": 0.05, ""maxSteps"": 200}
}]}";

        static Scenario ParseOne(string json)
        {
            List<ScenarioEntry> entries = ScenarioParser.Parse(json, "test.json");
            Assert.That(entries, Has.Count.EqualTo(1));
            Assert.That(entries[0].Error, Is.Null);
            return entries[0].Scenario;
        }

        [Test]
        public void Parse_OptionalFieldsAbsent_UnityDefaults()
        {
            Scenario s = ParseOne(k_Minimal);

            Assert.That(s.Body.GravityScale, Is.EqualTo(1f));
            Assert.That(s.Body.LinearDamping, Is.EqualTo(0f));
            Assert.That(s.ContactOffset, Is.EqualTo(0.01f));
            Assert.That(s.MaxTranslationSpeed, Is.EqualTo(100f));
            Assert.That(s.MaxGroundAngle, Is.EqualTo(45f));
            Assert.That(s.MaxTime, Is.EqualTo(600f), "without maxTime only maxSteps limits the search");
            Assert.That(s.Terrain[0].TwoSided, Is.True, "edge chains are solid from both sides, like EdgeCollider2D");
            Assert.That(s.Terrain[1].Angle, Is.EqualTo(0f));
        }

        [Test]
        public void Parse_OptionalFieldsGiven_ValuesKept()
        {
            string json = ScenarioJson.With(k_Minimal, "scenarios[0].contactOffset", "0.05");
            json = ScenarioJson.With(json, "scenarios[0].maxTranslationSpeed", "20");
            json = ScenarioJson.With(json, "scenarios[0].maxGroundAngle", "30");
            json = ScenarioJson.With(json, "scenarios[0].body.gravityScale", "-0.5");
            json = ScenarioJson.With(json, "scenarios[0].body.linearDamping", "0.25");
            json = ScenarioJson.With(json, "scenarios[0].predictor.maxTime", "3");
            json = ScenarioJson.With(json, "scenarios[0].terrain[0].twoSided", "false");

            Scenario s = ParseOne(json);

            Assert.That(s.ContactOffset, Is.EqualTo(0.05f));
            Assert.That(s.MaxTranslationSpeed, Is.EqualTo(20f));
            Assert.That(s.MaxGroundAngle, Is.EqualTo(30f));
            Assert.That(s.Body.GravityScale, Is.EqualTo(-0.5f));
            Assert.That(s.Body.LinearDamping, Is.EqualTo(0.25f));
            Assert.That(s.MaxTime, Is.EqualTo(3f));
            Assert.That(s.Terrain[0].TwoSided, Is.False);
        }

        [Test]
        public void Settings_CollisionDetectionAbsent_ContinuousLikeTheCore()
        {
            Scenario s = ParseOne(k_Minimal);

            PredictionSettings p = PredictionRunner.SettingsFor(s, MotionModel.FixedStep, new RunOptions());

            Assert.That(p.CollisionDetection, Is.EqualTo(CollisionDetection.Continuous));
        }

        [Test]
        public void Settings_CollisionDetectionDiscrete_PassedToTheCoreAndEchoed()
        {
            string json = ScenarioJson.With(k_Minimal, "scenarios[0].body.collisionDetection", "\"discrete\"");

            PredictionSettings p = PredictionRunner.SettingsFor(ParseOne(json), MotionModel.FixedStep, new RunOptions());
            CliRun run = CliRun.Of("predict", TempFiles.Write(json));

            Assert.That(p.CollisionDetection, Is.EqualTo(CollisionDetection.Discrete));
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(run.Result("minimal").GetProperty("collisionDetection").GetString(), Is.EqualTo("discrete"));
        }

        [Test]
        public void Parse_PolygonWithCollinearVertex_AcceptedAsTheCoreAcceptsIt()
        {
            string json = ScenarioJson.With("scenarios[0].terrain[3].points", "[[18, 0], [19, 0], [20, 0], [19, 1.5]]");

            Scenario s = ParseOne(json);

            Assert.That(s.Terrain[3].Points, Has.Length.EqualTo(4));
        }

        [Test]
        public void Parse_ClockwisePolygon_StoredCounterClockwise()
        {
            string json = ScenarioJson.With("scenarios[0].terrain[3].points", "[[0, 0], [0, 1], [1, 1], [1, 0]]");

            Scenario s = ParseOne(json);

            Vector2[] p = s.Terrain[3].Points;
            double area2 = 0;
            for (int i = 0; i < p.Length; i++)
                area2 += (double)p[i].X * p[(i + 1) % p.Length].Y - (double)p[(i + 1) % p.Length].X * p[i].Y;
            Assert.That(area2, Is.EqualTo(2.0).Within(1e-9), "positive signed area: counter-clockwise");
        }

        [Test]
        public void Settings_ScenarioFields_MappedOntoCore()
        {
            string json = ScenarioJson.With(k_Minimal, "scenarios[0].contactOffset", "0.03");
            json = ScenarioJson.With(json, "scenarios[0].maxTranslationSpeed", "50");
            json = ScenarioJson.With(json, "scenarios[0].maxGroundAngle", "40");
            json = ScenarioJson.With(json, "scenarios[0].predictor.maxTime", "2.5");
            Scenario s = ParseOne(json);

            PredictionSettings p = PredictionRunner.SettingsFor(s, MotionModel.Paper, new RunOptions());

            Assert.That(p.Model, Is.EqualTo(MotionModel.Paper));
            Assert.That(p.FixedDeltaTime, Is.EqualTo(0.02f));
            Assert.That(p.TimeStep, Is.EqualTo(0.05f));
            Assert.That(p.MaxSteps, Is.EqualTo(200));
            Assert.That(p.MaxTime, Is.EqualTo(2.5f));
            Assert.That(p.ContactOffset, Is.EqualTo(0.03f));
            Assert.That(p.MaxTranslationSpeed, Is.EqualTo(50f));
            Assert.That(p.MaxGroundAngle, Is.EqualTo(40f));
            Assert.That(p.Validate(), Is.EqualTo(SettingsProblem.None));
        }

        [Test]
        public void Settings_StepOptionWithFixedStep_ReplacesFixedDeltaTimeOnly()
        {
            Scenario s = ParseOne(k_Minimal);

            PredictionSettings p = PredictionRunner.SettingsFor(s, MotionModel.FixedStep, new RunOptions { Step = 0.01f, MaxSteps = 7 });

            Assert.That(p.FixedDeltaTime, Is.EqualTo(0.01f));
            Assert.That(p.TimeStep, Is.EqualTo(0.05f));
            Assert.That(p.MaxSteps, Is.EqualTo(7));
        }

        [Test]
        public void Settings_StepOptionWithAnalytic_ReplacesTimeStepOnly()
        {
            Scenario s = ParseOne(k_Minimal);

            PredictionSettings p = PredictionRunner.SettingsFor(s, MotionModel.Analytic, new RunOptions { Step = 0.1f });

            Assert.That(p.TimeStep, Is.EqualTo(0.1f));
            Assert.That(p.FixedDeltaTime, Is.EqualTo(0.02f));
            Assert.That(p.MaxSteps, Is.EqualTo(200));
        }

        [Test]
        public void Launch_BodyFields_MappedOntoCore()
        {
            string json = ScenarioJson.With(k_Minimal, "scenarios[0].body.gravityScale", "2");
            json = ScenarioJson.With(json, "scenarios[0].body.linearDamping", "0.5");
            Scenario s = ParseOne(json);

            LaunchState launch = PredictionRunner.LaunchFor(s);

            Assert.That(launch.Position, Is.EqualTo(new Vector2(0, 2)));
            Assert.That(launch.Velocity, Is.EqualTo(new Vector2(1, 0)));
            Assert.That(launch.Gravity, Is.EqualTo(new Vector2(0, -9.81f)));
            Assert.That(launch.GravityScale, Is.EqualTo(2f));
            Assert.That(launch.LinearDamping, Is.EqualTo(0.5f));
        }

        [Test]
        public void Parse_EmptyTerrain_Valid()
        {
            Scenario s = ParseOne(ScenarioJson.With(k_Minimal, "scenarios[0].terrain", "[]"));

            Assert.That(s.Terrain, Is.Empty);
        }

        [Test]
        public void Predict_EmptyTerrain_NoLandingExitZero()
        {
            string file = TempFiles.Write(ScenarioJson.With(k_Minimal, "scenarios[0].terrain", "[]"));

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(run.Result("minimal").GetProperty("status").GetString(), Is.EqualTo("no-landing"));
            Assert.That(run.Result("minimal").GetProperty("hit").GetBoolean(), Is.False);
        }
    }
}
