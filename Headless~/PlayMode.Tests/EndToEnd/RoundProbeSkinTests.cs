using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// A round body that ends a step exactly on the ground's visible face, in Continuous mode. Box2D's time-of-impact solver
    /// aims for a core distance of (radius + polygon skin) − 3·linearSlop, which a body resting on the face never reaches, so no
    /// TOI event comes in that step; the collide phase of the next step sees the pose within the skin and begins the contact.
    /// The prediction must name that next step: it casts circles and capsules a skin thinner with the skin added to the contact
    /// skin (only the sum decides the contact), and so stops where Box2D does. Truth: the twin's Box2D OnCollisionEnter2D.
    /// </summary>
    public sealed class RoundProbeSkinTests : PhysicsWorldFixture
    {
        const int k_StepsToFace = 40;

        [TestCase(CastShape.Circle, TestName = "RoundProbe_Circle_StepEndsOnTheFace_RegisteredInTheNextStep")]
        [TestCase(CastShape.Capsule, TestName = "RoundProbe_Capsule_StepEndsOnTheFace_RegisteredInTheNextStep")]
        [TestCase(CastShape.AttachedColliders, TestName = "RoundProbe_AttachedCircle_StepEndsOnTheFace_RegisteredInTheNextStep")]
        public void RoundProbe_StepEndsOnTheFace_RegisteredInTheNextStep(CastShape shape)
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            // From rest, Box2D's recurrence (v += g·h, then y += v·h) falls g·h²·n(n+1)/2 in n steps: start that far above the
            // height at which the body's bottom lies on the face y = 0.
            float bottom = shape == CastShape.Capsule ? 0.9f : 0.4f;
            float drop = -Gravity.y * Step * Step * k_StepsToFace * (k_StepsToFace + 1) / 2f;
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, bottom + drop), Vector2.zero);
            predictor.Body.collisionDetectionMode = CollisionDetectionMode2D.Continuous;
            predictor.CastShape = shape;
            Collider2D body;
            if (shape == CastShape.Capsule)
            {
                body = AddCapsule(predictor, new Vector2(0.6f, 1.8f));
                predictor.ProbeSize = new Vector2(0.6f, 1.8f);
                predictor.CapsuleDirection = CapsuleDirection2D.Vertical;
            }
            else
            {
                body = AddCircle(predictor, 0.4f);
                predictor.ProbeRadius = 0.4f;
            }
            ContactRecorder recorder = predictor.gameObject.AddComponent<ContactRecorder>();
            Sync();

            bool landed = predictor.TryPredictLanding(out LandingPrediction prediction);
            for (int call = 1; call <= MaxSimulatedSteps && recorder.Entries.Count == 0; call++)
            {
                recorder.CurrentStep = call;
                Physics2D.Simulate(Step);
                if (call == k_StepsToFace)
                    Assert.That(predictor.Body.position.y, Is.EqualTo(bottom).Within(1e-4f), "the engine's pose after the step ends on the face");
            }

            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(recorder.Entries.Count, Is.GreaterThan(0), "the engine sent no OnCollisionEnter2D");
            Assert.That(recorder.Entries[0].Other, Is.SameAs(ground));
            Assert.That(recorder.Entries[0].Step, Is.EqualTo(k_StepsToFace + 1), "the engine: the collide phase of the next step");
            Assert.That(prediction.Step, Is.EqualTo(recorder.Entries[0].Step), $"predicted t = {prediction.Time:F4} s");
            Assert.That(body.IsTouching(ground), Is.True);
        }
    }
}
