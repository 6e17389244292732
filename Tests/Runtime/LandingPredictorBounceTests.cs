using System;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// Contact sequences and moving platforms against Unity's own physics: predict, then step Physics2D and compare the body's
    /// state after each contact's resolving step. Compiled headless; run in Unity (PlayMode).
    /// </summary>
    public sealed class LandingPredictorBounceTests : PhysicsWorldFixture
    {
        const float k_PlaceTolerance = 0.02f;          // the 2 cm the conformance suite allows
        const float k_RelativeVelocityTolerance = 0.02f;
        const float k_AbsoluteVelocityTolerance = 0.02f;

        [Test]
        public void PredictBounces_BouncyBall_MatchesPhysicsAfterEachContact()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            LandingPredictor predictor = CreateBody("Ball", new Vector2(0f, 4f), new Vector2(1.5f, 0f));
            CircleCollider2D circle = AddCircle(predictor, 0.25f);
            circle.sharedMaterial = new PhysicsMaterial2D("Bouncy") { friction = 0.3f, bounciness = 0.6f };
            predictor.Body.collisionDetectionMode = CollisionDetectionMode2D.Continuous; // the settings' default model
            Sync();

            var contacts = new BounceContact[3];
            BounceResult result = predictor.PredictBounces(contacts, 3);
            Assert.That(result.Count, Is.EqualTo(3), $"status {result.Status}");
            Assert.That(contacts[0].Restitution, Is.EqualTo(0.6f).Within(1e-6f));

            Rigidbody2D body = predictor.Body;
            int simulated = 0;
            for (int k = 0; k < result.Count; k++)
            {
                BounceContact c = contacts[k];
                // The engine registers the contact and applies its impulse in the same step, the contact's Step.
                Assert.That(c.ResolvedStep, Is.EqualTo(c.Contact.Step), $"contact {k + 1}");
                while (simulated < c.ResolvedStep - 1)
                {
                    Physics2D.Simulate(Step);
                    simulated++;
                }
                Assert.That(circle.IsTouching(ground), Is.False, $"contact {k + 1}: not yet touching after step {simulated}");
                Physics2D.Simulate(Step);
                simulated++;
                Assert.That(circle.IsTouching(ground), Is.True, $"contact {k + 1}: registered during step {c.ResolvedStep}");
                Vector2 velocity = body.GetLinearVelocity();
                Vector2 expected = new Vector2(c.VelocityAfter.X, c.VelocityAfter.Y);
                float tolerance = k_RelativeVelocityTolerance * c.Contact.ImpactVelocity.Length() + k_AbsoluteVelocityTolerance;
                Assert.That((velocity - expected).magnitude, Is.LessThanOrEqualTo(tolerance),
                    $"contact {k + 1}: predicted {expected} after step {c.ResolvedStep}, physics {velocity}");
                Vector2 centre = body.worldCenterOfMass;
                Assert.That((centre - new Vector2(c.PositionAfter.X, c.PositionAfter.Y)).magnitude, Is.LessThanOrEqualTo(k_PlaceTolerance),
                    $"contact {k + 1}: centre {centre}");
            }
        }

        [Test]
        public void TryPredictLanding_OntoARisingKinematicPlatform_MatchesFirstPhysicsContact()
        {
            BoxCollider2D platform = CreateBox("Platform", new Vector2(0f, -0.5f), new Vector2(10f, 1f));
            Rigidbody2D lift = platform.gameObject.AddComponent<Rigidbody2D>();
            lift.bodyType = RigidbodyType2D.Kinematic;
            lift.SetLinearVelocity(new Vector2(0f, 2f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 5f), Vector2.zero);
            CircleCollider2D circle = AddCircle(predictor, 0.5f);
            Sync();

            Assert.That(predictor.TryPredictLanding(out LandingPrediction prediction), Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(platform));
            // Independent: the gap between the body (Box2D's recurrence) and the platform top (2·n·h) first within the offset.
            double y = 5.0, v = 0.0;
            int expected = 0;
            while (y - 0.5 - Physics2D.defaultContactOffset > 2.0 * expected * Step)
            {
                v += Gravity.y * Step;
                y += v * Step;
                expected++;
            }
            // Discrete collision: the collide phase of the next step registers the first pose within the skin.
            Assert.That(prediction.Step, Is.EqualTo(expected + 1), $"first pose within the skin after step {expected}");
            Assert.That(SimulateUntilTouching(circle, platform), Is.EqualTo(prediction.Step), "IsTouching first after the predicted step");
        }

        [Test]
        public void PlatformMotion_DeclaredVelocity_IsWhereThePlatformWillBe()
        {
            // A platform moved by script, currently beside the fall line, slides under it: the still world has nothing below.
            BoxCollider2D platform = CreateBox("Platform", new Vector2(-6f, -0.5f), new Vector2(2f, 1f));
            PlatformMotion motion = platform.gameObject.AddComponent<PlatformMotion>();
            motion.Velocity = new Vector2(6f, 0f);
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 5f), Vector2.zero);
            AddCircle(predictor, 0.25f);
            Sync();

            Assert.That(predictor.TryPredictLanding(out LandingPrediction prediction), Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(platform));
            double fall = Math.Sqrt(2.0 * (5.0 - 0.25) / -Gravity.y);
            Assert.That(prediction.Point.x, Is.EqualTo(0f).Within(1.01f), "on the platform, which is under the body then");
            Assert.That(prediction.Time, Is.EqualTo(fall).Within(2.0 * Step));
        }
    }
}
