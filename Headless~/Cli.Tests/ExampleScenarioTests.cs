using System;
using System.Collections.Generic;
using System.Text.Json;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// End to end: <c>predict</c> on each shipped example file, every model, against answers computed here: the Box2D
    /// recurrence in double for fixed-step, the exact parabola–line intersection for analytic, the paper's chord formula for paper.
    /// </summary>
    public sealed class ExampleScenarioTests
    {
        static IEnumerable<TestCaseData> Scenes(string model, bool closedFormOnly)
        {
            foreach (Flight f in ExampleScenes.All())
                if (!closedFormOnly || f.ClosedFormApplies)
                    yield return new TestCaseData(f).SetName("Predict" + Pascal(model) + "_" + Pascal(f.Name) + "_MatchesIndependentAnswer");
        }

        static IEnumerable<TestCaseData> FixedStepScenes() => Scenes("fixed-step", false);
        static IEnumerable<TestCaseData> AnalyticScenes() => Scenes("analytic", true);
        static IEnumerable<TestCaseData> PaperScenes() => Scenes("paper", true);

        [TestCaseSource(nameof(FixedStepScenes))]
        public void FixedStep_ExampleScene_StepAndTimeOfBox2DRecurrence(Flight f)
        {
            Kinematics.Contact expected = Kinematics.FixedStep(f);
            JsonElement r = Predict(f, "fixed-step");

            Assert.That(r.GetProperty("step").GetInt32(), Is.EqualTo(expected.Step));
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(expected.Time).Within(1e-4));
            AssertVector(r, "centerOfMass", expected.X, expected.Y, 1e-3);
            AssertVector(r, "impactVelocity", expected.Vx, expected.Vy, 1e-3);
            AssertContactPoint(r, f, f.Reach + expected.Gap);
        }

        [TestCaseSource(nameof(AnalyticScenes))]
        public void Analytic_ExampleScene_ExactParabolaIntersection(Flight f)
        {
            Kinematics.Contact expected = Kinematics.Parabola(f);
            JsonElement r = Predict(f, "analytic");

            // The core refines to 0.1 mm along the path; 0.2 mm leaves room for float rounding.
            double speedIn = Math.Abs(f.Nx * expected.Vx + f.Ny * expected.Vy);
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(expected.Time).Within(2e-4 / speedIn + 1e-5));
            Assert.That(r.GetProperty("step").GetInt32(), Is.EqualTo(expected.Step));
            AssertVector(r, "centerOfMass", expected.X, expected.Y, 2e-4);
            AssertVector(r, "impactVelocity", expected.Vx, expected.Vy, 2e-3);
            AssertContactPoint(r, f, f.Reach);
        }

        [TestCaseSource(nameof(PaperScenes))]
        public void Paper_ExampleScene_PaperChordFormula(Flight f)
        {
            Kinematics.Contact expected = Kinematics.Paper(f);
            JsonElement r = Predict(f, "paper");

            Assert.That(r.GetProperty("step").GetInt32(), Is.EqualTo(expected.Step));
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(expected.Time).Within(1e-4));
            AssertVector(r, "centerOfMass", expected.X, expected.Y, 1e-3);
            AssertContactPoint(r, f, f.Reach);
        }

        [Test]
        public void PredictAnalytic_DropFromRest_TimeIsRootOfTwoHOverG()
        {
            JsonElement r = CliRunOk("predict", TempFiles.Example("flat-ground.json"), "--model", "analytic").Result("drop-from-rest");

            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(Math.Sqrt(2 * 3 / 9.81)).Within(1e-4));
            AssertVector(r, "point", 0, 0, 2e-4);
        }

        [Test]
        public void PredictAnalytic_HorizontalLaunch_LandsAtVxTimesT()
        {
            JsonElement r = CliRunOk("predict", TempFiles.Example("flat-ground.json"), "--model", "analytic").Result("horizontal-launch");

            double t = Math.Sqrt(2 * 2 / 9.81);
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(t).Within(1e-4));
            AssertVector(r, "point", 3 * t, 0, 3e-4);
        }

        [Test]
        public void PredictFixedStep_StepOption_ChangesThePhysicsStep()
        {
            Flight f = null;
            foreach (Flight scene in ExampleScenes.All())
                if (scene.Name == "drop-from-rest") f = scene;
            f.FixedDeltaTime = 0.01;
            Kinematics.Contact expected = Kinematics.FixedStep(f);

            JsonElement r = CliRunOk("predict", TempFiles.Example(f.File), "--step", "0.01").Result(f.Name);

            Assert.That(r.GetProperty("deltaTime").GetDouble(), Is.EqualTo(0.01).Within(1e-9));
            Assert.That(r.GetProperty("step").GetInt32(), Is.EqualTo(expected.Step));
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(expected.Time).Within(1e-4));
        }

        [Test]
        public void PredictFixedStep_MaxStepsBelowLanding_NoLanding()
        {
            JsonElement r = CliRunOk("predict", TempFiles.Example("flat-ground.json"), "--max-steps", "38").Result("drop-from-rest");

            Assert.That(r.GetProperty("status").GetString(), Is.EqualTo("no-landing"), "the Box2D recurrence lands in step 39");
            Assert.That(r.GetProperty("hit").GetBoolean(), Is.False);
            Assert.That(r.GetProperty("point").ValueKind, Is.EqualTo(JsonValueKind.Null));
        }

        static JsonElement Predict(Flight f, string model)
        {
            JsonElement r = CliRunOk("predict", TempFiles.Example(f.File), "--model", model).Result(f.Name);
            Assert.That(r.GetProperty("status").GetString(), Is.EqualTo("landed"));
            Assert.That(r.GetProperty("hit").GetBoolean(), Is.True);
            Assert.That(r.GetProperty("model").GetString(), Is.EqualTo(model));
            Assert.That(r.GetProperty("surface").GetString(), Is.EqualTo(f.Surface));
            Assert.That(r.GetProperty("surfaceAngle").GetDouble(), Is.EqualTo(f.SurfaceAngle).Within(0.01));
            Assert.That(r.GetProperty("terrainIndex").GetInt32(), Is.EqualTo(f.TerrainIndex));
            AssertVector(r, "normal", f.Nx, f.Ny, 1e-4);
            Assert.That(r.GetProperty("casts").GetInt32(), Is.GreaterThan(0));
            return r;
        }

        /// <summary>The contact point lies on the surface, <paramref name="reach"/> from the body centre against the normal.</summary>
        static void AssertContactPoint(JsonElement r, Flight f, double reach)
        {
            JsonElement point = r.GetProperty("point"), body = r.GetProperty("centerOfMass");
            double px = point[0].GetDouble(), py = point[1].GetDouble();
            Assert.That(f.Nx * px + f.Ny * py, Is.EqualTo(f.C).Within(1e-3), "on the surface line");
            Assert.That(px, Is.InRange(f.MinX, f.MaxX));
            Assert.That(py, Is.InRange(f.MinY, f.MaxY));
            Assert.That(px, Is.EqualTo(body[0].GetDouble() - f.Nx * reach).Within(2e-3));
            Assert.That(py, Is.EqualTo(body[1].GetDouble() - f.Ny * reach).Within(2e-3));
        }

        static void AssertVector(JsonElement r, string field, double x, double y, double tolerance)
        {
            JsonElement v = r.GetProperty(field);
            Assert.That(v.GetArrayLength(), Is.EqualTo(2), field);
            Assert.That(v[0].GetDouble(), Is.EqualTo(x).Within(tolerance), field + "[0]");
            Assert.That(v[1].GetDouble(), Is.EqualTo(y).Within(tolerance), field + "[1]");
        }

        static CliRun CliRunOk(params string[] args)
        {
            CliRun run = CliRun.Of(args);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            return run;
        }

        static string Pascal(string kebab)
        {
            var parts = kebab.Split('-');
            for (int i = 0; i < parts.Length; i++)
                parts[i] = parts[i].Length == 0 ? "" : char.ToUpperInvariant(parts[i][0]) + parts[i].Substring(1);
            return string.Join("", parts);
        }
    }
}
