using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// <c>plan</c> against the textbook ballistic answers (no damping, no skin, the exact parabola of the analytic model), for
    /// targets below, level with and above the launch. Truth is computed here in double precision from the closed forms.
    /// </summary>
    public sealed class PlanClosedFormTests
    {
        const double k_G = PlanScene.G;

        /// <summary>The planner's tolerance is 0.01 on the landing point: over a flight of about a second the velocity is within a few hundredths.</summary>
        const double k_Velocity = 0.03;

        static IEnumerable<TestCaseData> Targets()
        {
            yield return new TestCaseData(6.0, 0.0).SetName("{m}_Level");
            yield return new TestCaseData(5.0, -1.5).SetName("{m}_Below");
            yield return new TestCaseData(4.0, 1.5).SetName("{m}_Above");
        }

        static (float X, float Y) Planned(double d, double h, string constraint, string model = "analytic")
        {
            CliRun run = CliRun.Of("plan", TempFiles.Write(PlanScene.Json(d, h, constraint)), "--model", model);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            var result = PlanScene.First(run);
            Assert.That(result.GetProperty("status").GetString(), Is.EqualTo("found"), run.Stdout);
            return PlanScene.Vector(result.GetProperty("velocity"));
        }

        [TestCaseSource(nameof(Targets))]
        public void Plan_FixedSpeed_LowAndHighArcs(double d, double h)
        {
            // Slow enough that both arcs come down onto the target (a target met on the way up is no landing).
            double v = 8;
            // tan θ = (v² ∓ √(v⁴ − g(g d² + 2 h v²))) / (g d): the two angles that reach (d, h) at speed v.
            double root = Math.Sqrt(v * v * v * v - k_G * (k_G * d * d + 2 * h * v * v));
            foreach (bool high in new[] { false, true })
            {
                double angle = Math.Atan((v * v + (high ? root : -root)) / (k_G * d));
                (float vx, float vy) = Planned(d, h, @", ""speed"": 8, ""arc"": """ + (high ? "high" : "low") + @"""");

                Assert.That(vx, Is.EqualTo(v * Math.Cos(angle)).Within(k_Velocity), high ? "high" : "low");
                Assert.That(vy, Is.EqualTo(v * Math.Sin(angle)).Within(k_Velocity), high ? "high" : "low");
                Assert.That(Math.Sqrt(vx * vx + vy * vy), Is.EqualTo(v).Within(1e-3), "the speed is the one fixed");
            }
        }

        [TestCaseSource(nameof(Targets))]
        public void Plan_FixedTime(double d, double h)
        {
            double t = 1.2;
            // x = vx t, y = vy t − g t²/2.
            (float vx, float vy) = Planned(d, h, @", ""time"": 1.2");

            Assert.That(vx, Is.EqualTo(d / t).Within(k_Velocity));
            Assert.That(vy, Is.EqualTo((h + k_G * t * t / 2) / t).Within(k_Velocity));
        }

        [TestCaseSource(nameof(Targets))]
        public void Plan_FixedApexHeight(double d, double h)
        {
            double apex = 2.5;
            // Up to the apex: vy = √(2 g H) in vy/g seconds; down from H to h in √(2 (H − h)/g) seconds; vx covers d in the sum.
            double vy = Math.Sqrt(2 * k_G * apex), time = vy / k_G + Math.Sqrt(2 * (apex - h) / k_G);
            (float px, float py) = Planned(d, h, @", ""apexHeight"": 2.5");

            Assert.That(py, Is.EqualTo(vy).Within(k_Velocity));
            Assert.That(px, Is.EqualTo(d / time).Within(k_Velocity));
        }

        [TestCaseSource(nameof(Targets))]
        public void Plan_MinimumSpeed(double d, double h)
        {
            // The least launch speed reaching (d, h): v² = g (h + √(d² + h²)), at tan θ = v² / (g d).
            double v2 = k_G * (h + Math.Sqrt(d * d + h * h));
            double angle = Math.Atan(v2 / (k_G * d));
            (float vx, float vy) = Planned(d, h, "");

            Assert.That(vx * vx + vy * vy, Is.EqualTo(v2).Within(1e-3 * v2), "the speed is a minimum: flat in the angle, so it is met closely");
            Assert.That(Math.Atan2(vy, vx), Is.EqualTo(angle).Within(0.02), "the angle of least speed (radians)");
        }

        [Test]
        public void Plan_SpeedBelowTheLeast_Unreachable()
        {
            double d = 6, h = 0, least = Math.Sqrt(k_G * (h + Math.Sqrt(d * d + h * h)));
            CliRun run = CliRun.Of("plan", TempFiles.Write(PlanScene.Json(d, h, @", ""speed"": " + (least * 0.95).ToString("R", System.Globalization.CultureInfo.InvariantCulture))));

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(PlanScene.First(run).GetProperty("status").GetString(), Is.EqualTo("unreachable"));
        }
    }
}
