using System;
using System.Collections.Generic;
using System.Text.Json;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// The velocity <c>plan</c> returns, launched with <c>predict</c> in the same scene, lands at the target within the
    /// planner's 0.01 tolerance, and the plan's <c>landing</c> is exactly what <c>predict</c> says of that launch: for both
    /// models, every constraint, with damping and without.
    /// </summary>
    public sealed class PlanRoundTripTests
    {
        static IEnumerable<TestCaseData> Cases()
        {
            foreach (string model in new[] { "fixed-step", "analytic" })
                foreach ((string name, string constraint) in new[] { ("Least", ""), ("Speed", @", ""speed"": 11"), ("High", @", ""speed"": 11, ""arc"": ""high"""),
                    ("Time", @", ""time"": 0.9"), ("Apex", @", ""apexHeight"": 3") })
                    foreach ((string bodyName, string body) in new[] { ("", ""), ("Damped", @", ""linearDamping"": 0.4") })
                        yield return new TestCaseData(model, constraint, body).SetName("Plan_RoundTrip_" + model + "_" + name + bodyName);
        }

        [TestCaseSource(nameof(Cases))]
        public void Plan_VelocityFedToPredict_LandsOnTarget(string model, string constraint, string body)
        {
            double x = 5.5, y = -0.75;
            CliRun plan = CliRun.Of("plan", TempFiles.Write(PlanScene.Json(x, y, constraint, body)), "--model", model);
            Assert.That(plan.ExitCode, Is.EqualTo(0), plan.Stderr);
            JsonElement result = PlanScene.First(plan);
            Assert.That(result.GetProperty("status").GetString(), Is.EqualTo("found"), plan.Stdout);
            (float vx, float vy) = PlanScene.Vector(result.GetProperty("velocity"));

            CliRun predict = CliRun.Of("predict", TempFiles.Write(PlanScene.Launched(x, y, vx, vy, body)), "--model", model);

            Assert.That(predict.ExitCode, Is.EqualTo(0), predict.Stderr);
            JsonElement landing = PlanScene.First(predict);
            Assert.That(landing.GetProperty("status").GetString(), Is.EqualTo("landed"));
            (float px, float py) = PlanScene.Vector(landing.GetProperty("point"));
            Assert.That(Math.Sqrt((px - x) * (px - x) + (py - y) * (py - y)), Is.LessThanOrEqualTo(0.01), "lands within the tolerance of the target");
            JsonElement planned = result.GetProperty("landing");
            foreach (string field in new[] { "time", "step", "point", "centerOfMass", "impactVelocity", "terrainIndex" })
                Assert.That(JsonSerializer.Serialize(planned.GetProperty(field)), Is.EqualTo(JsonSerializer.Serialize(landing.GetProperty(field))), field);
        }
    }
}
