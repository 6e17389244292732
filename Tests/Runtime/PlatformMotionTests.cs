using System;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// Which moving platforms a prediction follows: the one under the path even when more than
    /// <c>PhysicsCastContext.MaxMovers</c> others are enabled, and a platform with a non-finite velocity as a still one (cast
    /// where it is) by landing and bounce predictions alike. Truth from the closed-form fall time. Run in Unity (PlayMode).
    /// </summary>
    public sealed class PlatformMotionTests : PhysicsWorldFixture
    {
        const int k_FarPlatforms = 8; // PhysicsCastContext.MaxMovers: a full set of movers enabled before the one that matters

        [Test]
        public void ManyMovingPlatforms_TheOneSlidingUnderTheBody_IsStillFollowed()
        {
            for (int i = 0; i < k_FarPlatforms; i++)
            {
                BoxCollider2D far = CreateBox("Far " + i, new Vector2(200f + 10f * i, -0.5f), new Vector2(2f, 1f));
                far.gameObject.AddComponent<PlatformMotion>().Velocity = new Vector2(1f, 0f);
            }
            // Enabled last: beside the fall line now, under it when the body arrives.
            BoxCollider2D platform = CreateBox("Platform", new Vector2(-6f, -0.5f), new Vector2(2f, 1f));
            platform.gameObject.AddComponent<PlatformMotion>().Velocity = new Vector2(6f, 0f);
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 5f), Vector2.zero);
            AddCircle(predictor, 0.25f);
            Sync();

            Assert.That(predictor.TryPredictLanding(out LandingPrediction prediction), Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(platform));
            double fall = Math.Sqrt(2.0 * (5.0 - 0.25) / -Gravity.y);
            Assert.That(prediction.Time, Is.EqualTo(fall).Within(2.0 * Step));
        }

        [Test]
        public void NonFiniteVelocity_IsStoredAsZero_AndThePlatformIsCastWhereItIs()
        {
            BoxCollider2D platform = CreateBox("Platform", new Vector2(0f, -0.5f), new Vector2(4f, 1f));
            PlatformMotion motion = platform.gameObject.AddComponent<PlatformMotion>();
            motion.Velocity = new Vector2(3f, 1f);
            motion.Velocity = new Vector2(float.NaN, 0f);
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 5f), Vector2.zero);
            AddCircle(predictor, 0.25f);
            Sync();

            Assert.That(motion.Velocity, Is.EqualTo(Vector2.zero));
            Assert.That(motion.EffectiveVelocity, Is.EqualTo(Vector2.zero));
            motion.Velocity = new Vector2(0f, float.PositiveInfinity);
            Assert.That(motion.Velocity, Is.EqualTo(Vector2.zero), "infinite: zero too");

            Assert.That(predictor.TryPredictLanding(out LandingPrediction landing), Is.True, $"status {landing.Status}");
            Assert.That(landing.Collider, Is.SameAs(platform));
            double fall = Math.Sqrt(2.0 * (5.0 - 0.25) / -Gravity.y);
            Assert.That(landing.Time, Is.EqualTo(fall).Within(2.0 * Step));
            var contacts = new BounceContact[1];
            BounceResult bounces = predictor.PredictBounces(contacts, 1);
            Assert.That(bounces.Count, Is.EqualTo(1), $"bounce status {bounces.Status}");
            Assert.That(contacts[0].Contact.Time, Is.EqualTo(landing.Time).Within(1e-4f), "bounces see the same still platform");
        }
    }
}
