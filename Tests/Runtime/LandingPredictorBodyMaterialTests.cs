using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// The body's own material in a bounce, by Unity's rule (Collider2D.sharedMaterial: a collider without a material uses its
    /// Rigidbody2D's sharedMaterial, else the defaults): the predictor takes the body's first enabled non-trigger collider and
    /// its material under that rule, and the engine bounces the ball off the ground with it. Compiled headless; run in Unity.
    /// </summary>
    public sealed class LandingPredictorBodyMaterialTests : PhysicsWorldFixture
    {
        const float k_VelocityTolerance = 0.02f; // relative to the impact speed, plus as much in m/s, as the bounce tests allow

        [Test]
        public void PredictBounces_FirstColliderWithoutMaterial_UsesTheRigidbodyMaterial()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            LandingPredictor predictor = CreateBody("Ball", new Vector2(0f, 3f), Vector2.zero);
            predictor.Body.collisionDetectionMode = CollisionDetectionMode2D.Continuous;
            var bodyMaterial = new PhysicsMaterial2D("Body") { friction = 0.2f, bounciness = 0.5f };
            predictor.Body.sharedMaterial = bodyMaterial;
            // The first collider (the feet) has no material of its own: it bounces with the Rigidbody2D's. A second one (a head
            // 1 m up, never touching) has a very bouncy material, which must not stand in for the body's.
            CircleCollider2D feet = AddCircle(predictor, 0.25f);
            CircleCollider2D head = AddCircle(predictor, 0.1f);
            head.offset = new Vector2(0f, 1f);
            head.sharedMaterial = new PhysicsMaterial2D("Head") { friction = 0.1f, bounciness = 0.9f };
            Sync();

            Assert.That(predictor.Settings.BodyMaterial.Bounciness, Is.EqualTo(bodyMaterial.bounciness), "Settings carries the body's material");
            Assert.That(predictor.Settings.BodyMaterial.Friction, Is.EqualTo(bodyMaterial.friction));
            var contacts = new BounceContact[1];
            BounceResult result = predictor.PredictBounces(contacts, 1);
            Assert.That(result.Count, Is.EqualTo(1), $"status {result.Status}");
            BounceContact contact = contacts[0];
            // Unity mixes bounciness by the larger of the two (the ground has the default, 0).
            Assert.That(contact.Restitution, Is.EqualTo(bodyMaterial.bounciness).Within(1e-6f));

            // The engine: the feet touch the ground in the contact's resolving step and leave with the predicted velocity.
            for (int call = 1; call < contact.ResolvedStep; call++)
                Physics2D.Simulate(Step);
            Assert.That(feet.IsTouching(ground), Is.False, "not yet touching before the resolving step");
            Physics2D.Simulate(Step);
            Assert.That(feet.IsTouching(ground), Is.True, $"touching after step {contact.ResolvedStep}");
            Vector2 velocity = predictor.Body.GetLinearVelocity();
            var expected = new Vector2(contact.VelocityAfter.X, contact.VelocityAfter.Y);
            float tolerance = k_VelocityTolerance * contact.Contact.ImpactVelocity.Length() + k_VelocityTolerance;
            Assert.That((velocity - expected).magnitude, Is.LessThanOrEqualTo(tolerance), $"predicted {expected}, engine {velocity}");
            Assert.That(velocity.y, Is.GreaterThan(0.4f * contact.Contact.ImpactVelocity.Length()), "the engine bounced it back up (e = 0.5)");
        }
    }
}
