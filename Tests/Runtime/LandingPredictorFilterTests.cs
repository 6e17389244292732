using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>Which hits count: own colliders, triggers and one-way platforms. Compiled headless; run in Unity.</summary>
    public sealed class LandingPredictorFilterTests : PhysicsWorldFixture
    {
        const float k_Radius = 0.5f;

        [Test]
        public void RayFromBodyCentre_StartsInsideOwnCollider_LandsOnGroundInstead()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            AddCircle(predictor, k_Radius);
            predictor.CastShape = CastShape.Ray; // from the centre, i.e. inside the body's own circle
            predictor.ProbeOffset = Vector2.zero;
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(prediction.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(prediction.Collider, Is.SameAs(ground));
            Assert.That(prediction.Point.y, Is.EqualTo(0f).Within(1e-3f), "the ray meets the ground's top face");
        }

        [Test]
        public void TriggerBelowBody_TriggersExcluded_LandsOnGround()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            CreateTrigger();
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 4f), Vector2.zero);
            AddCircle(predictor, k_Radius);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(prediction.Collider, Is.SameAs(ground), $"status {prediction.Status}");
        }

        [Test]
        public void TriggerBelowBody_TriggersIncluded_LandsOnTrigger()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            BoxCollider2D trigger = CreateTrigger();
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 4f), Vector2.zero);
            AddCircle(predictor, k_Radius);
            predictor.IncludeTriggers = true;
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(prediction.Collider, Is.SameAs(trigger), $"status {prediction.Status}");
        }

        [Test]
        public void OneWayPlatform_JumpFromBelow_PassesThroughAndLandsOnTop()
        {
            BoxCollider2D platform = CreateOneWayPlatform("Platform", new Vector2(0f, 2.25f), new Vector2(4f, 0.5f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.5f), new Vector2(0f, 9f)); // apex ≈ 4.6, above the top (2.5)
            AddCircle(predictor, k_Radius);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(prediction.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(prediction.Collider, Is.SameAs(platform));
            Assert.That(prediction.Normal.y, Is.GreaterThan(0.99f), "landed on the top face, not the underside");
            // The body is Discrete (the default): BodyPosition is the first pose within the contact offset of the top, which lies
            // at most one step's fall below it.
            float restingHeight = 2.5f + k_Radius;
            float fall = System.Math.Abs(prediction.ImpactVelocity.y) * Step;
            Assert.That(prediction.BodyPosition.y, Is.InRange(restingHeight - fall, restingHeight + Physics2D.defaultContactOffset + 1e-3f));

            // Physics agrees: well after the predicted step the body rests on the platform's top.
            for (int i = 0; i < prediction.Step + 50; i++)
                Physics2D.Simulate(Step);
            Assert.That(predictor.Body.position.y, Is.EqualTo(restingHeight).Within(0.05f), "body height after landing");
        }

        [Test]
        public void OneWayHandlingOff_JumpFromBelow_HitsTheUnderside()
        {
            BoxCollider2D platform = CreateOneWayPlatform("Platform", new Vector2(0f, 2.25f), new Vector2(4f, 0.5f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.5f), new Vector2(0f, 9f));
            AddCircle(predictor, k_Radius);
            predictor.OneWayPlatforms = false;
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(prediction.Collider, Is.SameAs(platform), $"status {prediction.Status}");
            Assert.That(prediction.Surface, Is.EqualTo(SurfaceKind.Ceiling));
        }

        BoxCollider2D CreateTrigger()
        {
            BoxCollider2D trigger = CreateBox("Trigger", new Vector2(0f, 1.5f), new Vector2(4f, 0.5f));
            trigger.isTrigger = true;
            return trigger;
        }
    }
}
