using System;
using System.Text.Json;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// <c>predictor.bounces</c> against closed forms: a ball dropped on flat ground with restitution e leaves each contact above
    /// Unity's 1 m/s bounce threshold with e times its approach speed, and stops at the first contact below it.
    /// </summary>
    public sealed class BounceClosedFormTests
    {
        const double g = DropScene.G;

        /// <summary>
        /// The exact parabola (analytic model): arriving at v₀ = √(2gH) after √(2H/g), then after contact k at e^(k+1)·v₀, airborne
        /// 2·e^(k+1)·v₀/g. With e = 0.5 from 3 m the speeds are 7.67, 3.84, 1.92, 0.96: the fourth is under the threshold.
        /// </summary>
        [Test]
        public void Bounces_Analytic_SpeedRatioAndTimesOfTheClosedForm()
        {
            double h = 3, e = 0.5, v0 = Math.Sqrt(2 * g * h);
            JsonElement r = DropScene.Predict(DropScene.Json(h, @", ""restitution"": 0.5, ""friction"": 0", "", @", ""bounces"": 6"), "analytic");

            JsonElement contacts = r.GetProperty("contacts");
            Assert.That(contacts.GetArrayLength(), Is.EqualTo(4), r.GetRawText());
            Assert.That(r.GetProperty("sequence").GetString(), Is.EqualTo("at-rest"));
            double time = Math.Sqrt(2 * h / g), speed = v0;
            for (int k = 0; k < 4; k++)
            {
                JsonElement c = contacts[k];
                Assert.That(c.GetProperty("time").GetDouble(), Is.EqualTo(time).Within(1e-3), "contact " + k + " time");
                Assert.That(DropScene.Y(c.GetProperty("impactVelocity")), Is.EqualTo(-speed).Within(1e-3), "contact " + k + " approach");
                bool above = speed > 1;
                Assert.That(c.GetProperty("bounced").GetBoolean(), Is.EqualTo(above), "contact " + k);
                Assert.That(DropScene.Y(c.GetProperty("velocityAfter")), Is.EqualTo(above ? e * speed : 0).Within(1e-3), "contact " + k + " rebound");
                speed *= e;
                time += 2 * speed / g;
            }
        }

        /// <summary>
        /// The fixed-step model resolves a contact as Box2D does, on the velocity the solver sees: the impact velocity when the
        /// continuous phase catches the touch, or one gravity step more when the next step does. Either way the rebound is e
        /// times it, so it lies in [e·|v|, e·(|v| + g·h)].
        /// </summary>
        [TestCase(0.6)]
        [TestCase(0.8)]
        public void Bounces_FixedStep_ReboundIsETimesTheApproach(double e)
        {
            double step = 0.02;
            string body = @", ""restitution"": " + e.ToString("R", System.Globalization.CultureInfo.InvariantCulture) + @", ""friction"": 0";
            JsonElement r = DropScene.Predict(DropScene.Json(3, body, "", @", ""bounces"": 12"), "fixed-step");

            JsonElement contacts = r.GetProperty("contacts");
            Assert.That(contacts.GetArrayLength(), Is.GreaterThanOrEqualTo(3));
            int bounced = 0;
            foreach (JsonElement c in contacts.EnumerateArray())
            {
                double approach = -DropScene.Y(c.GetProperty("impactVelocity")), after = DropScene.Y(c.GetProperty("velocityAfter"));
                if (approach > 1 + g * step)
                {
                    Assert.That(c.GetProperty("bounced").GetBoolean(), Is.True, c.GetRawText());
                    Assert.That(after, Is.InRange(e * approach * (1 - 1e-5), e * (approach + g * step) * (1 + 1e-5)), c.GetRawText());
                    bounced++;
                }
                else if (!c.GetProperty("bounced").GetBoolean())
                    Assert.That(after, Is.EqualTo(0).Within(1e-4), "a contact that does not bounce stops the body (no friction, no tangential speed)");
            }
            Assert.That(bounced, Is.GreaterThanOrEqualTo(3));
        }

        [Test]
        public void Bounces_Zero_NoContactsField()
        {
            JsonElement r = DropScene.Predict(DropScene.Json(3, @", ""restitution"": 0.5", "", ""), "fixed-step");

            Assert.That(r.TryGetProperty("contacts", out _), Is.False, "bounces 0 is the first contact only, as predict always was");
        }

        [Test]
        public void Bounces_FirstContact_IsThePrediction()
        {
            string json = DropScene.Json(2.5, @", ""restitution"": 0.7", "", @", ""bounces"": 2", 0.5);
            JsonElement r = DropScene.Predict(json, "fixed-step");

            JsonElement first = r.GetProperty("contacts")[0];
            foreach (string field in new[] { "time", "step", "point", "centerOfMass", "impactVelocity", "terrainIndex" })
                Assert.That(JsonSerializer.Serialize(first.GetProperty(field)), Is.EqualTo(JsonSerializer.Serialize(r.GetProperty(field))), field);
        }

        /// <summary>Unity's mix: friction √(f₁·f₂), restitution max(r₁, r₂).</summary>
        [Test]
        public void Bounces_Materials_MixedAsUnity()
        {
            string json = DropScene.Json(2, @", ""restitution"": 0.3, ""friction"": 0.9", "", @", ""bounces"": 1")
                .Replace(@"[[-20, 0], [20, 0]]}", @"[[-20, 0], [20, 0]], ""restitution"": 0.7, ""friction"": 0.4}");
            JsonElement c = DropScene.Predict(json, "analytic").GetProperty("contacts")[0];

            Assert.That(c.GetProperty("restitution").GetDouble(), Is.EqualTo(0.7).Within(1e-6));
            Assert.That(c.GetProperty("friction").GetDouble(), Is.EqualTo(Math.Sqrt(0.9 * 0.4)).Within(1e-6));
        }
    }
}
