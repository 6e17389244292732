using System;
using System.Text.Json;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>Terrain with <c>velocity</c>: the body lands where and when the platform meets it, by closed forms computed here.</summary>
    public sealed class MovingTerrainTests
    {
        const double k_G = DropScene.G, k_H = 0.02;

        /// <summary>A platform (terrain[1]) with its top at y = 0 at the start, rising at <paramref name="u"/>, well above the ground.</summary>
        static string Rising(double height, double u, string extra = "") =>
            DropScene.Json(height, extra, @", {""type"": ""box"", ""center"": [0, -0.25], ""size"": [4, 0.5], ""velocity"": [0, "
                + u.ToString("R", System.Globalization.CultureInfo.InvariantCulture) + "]}", "")
                .Replace("[[-20, 0], [20, 0]]", "[[-20, -30], [20, -30]]");

        /// <summary>The exact parabola meets the top y = u·t when H − g t²/2 = u t: t = (−u + √(u² + 2gH)) / g.</summary>
        [TestCase(1.0)]
        [TestCase(-1.5)]
        public void Rising_Analytic_WhereAndWhenTheClosedFormSays(double u)
        {
            double height = 4, t = (-u + Math.Sqrt(u * u + 2 * k_G * height)) / k_G;

            JsonElement r = DropScene.Predict(Rising(height, u), "analytic");

            Assert.That(r.GetProperty("terrainIndex").GetInt32(), Is.EqualTo(1));
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(t).Within(1e-4));
            Assert.That(DropScene.Y(r.GetProperty("point")), Is.EqualTo(u * t).Within(1e-4));
        }

        /// <summary>
        /// The engine's steps: v_n = −g·h·n, y_n = H − g·h²·n(n+1)/2, the body moving in a straight line within each step while
        /// the platform moves from u·h·(n−1) to u·h·n; the touch is where the two straight motions meet.
        /// </summary>
        [TestCase(1.0)]
        [TestCase(-1.5)]
        public void Rising_FixedStep_MeetsTheSteppedClosedForm(double u)
        {
            double height = 4, before = height, t = double.NaN, y = double.NaN;
            for (int n = 1; n < 1000; n++)
            {
                double after = height - k_G * k_H * k_H * n * (n + 1) / 2;
                double gapBefore = before - u * k_H * (n - 1), gapAfter = after - u * k_H * n;
                if (gapAfter <= 0)
                {
                    double s = gapBefore / (gapBefore - gapAfter);
                    t = (n - 1 + s) * k_H;
                    y = u * t;
                    break;
                }
                before = after;
            }

            JsonElement r = DropScene.Predict(Rising(height, u), "fixed-step");

            Assert.That(r.GetProperty("terrainIndex").GetInt32(), Is.EqualTo(1));
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(t).Within(1e-4));
            Assert.That(DropScene.Y(r.GetProperty("point")), Is.EqualTo(y).Within(1e-4));
        }

        /// <summary>A platform sliding in from the side: it is under the body only when the body arrives; the drop time is √(2H/g).</summary>
        [Test]
        public void Sliding_Analytic_LandsOnThePlatformWhereItWillBe()
        {
            double height = 3, t = Math.Sqrt(2 * height / k_G);
            string json = DropScene.Json(height, "", @", {""type"": ""box"", ""center"": [6, -0.25], ""size"": [2, 0.5], ""velocity"": [-4, 0]}", "", 2)
                .Replace("[[-20, 0], [20, 0]]", "[[-20, -2], [20, -2]]");

            JsonElement r = DropScene.Predict(json, "analytic");

            Assert.That(r.GetProperty("terrainIndex").GetInt32(), Is.EqualTo(1), "lands on the platform, not the floor 2 m below");
            Assert.That(r.GetProperty("time").GetDouble(), Is.EqualTo(t).Within(1e-4));
            Assert.That(r.GetProperty("point")[0].GetDouble(), Is.EqualTo(2).Within(1e-4));
        }

        /// <summary>A contact on a moving surface is solved on the relative velocity: v_after = u − e·(v − u).</summary>
        [Test]
        public void Rising_Bounce_SolvedOnTheRelativeVelocity()
        {
            double height = 4, u = 1, e = 0.8, t = (-u + Math.Sqrt(u * u + 2 * k_G * height)) / k_G, v = -k_G * t;

            JsonElement r = DropScene.Predict(Rising(height, u, @", ""restitution"": 0.8, ""friction"": 0").Replace(@"""maxSteps"": 1000", @"""maxSteps"": 1000, ""bounces"": 1"), "analytic");

            JsonElement c = r.GetProperty("contacts")[0];
            Assert.That(DropScene.Y(c.GetProperty("velocityAfter")), Is.EqualTo(u - e * (v - u)).Within(1e-3));
        }
    }
}
