using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// A long contact sequence keeps every contact's collider: a weightless ball with bounciness 1 bounces between a floor and a
    /// ceiling, so contact k is on the floor for even k and on the ceiling for odd k (the geometry says so; its normal confirms
    /// it). Each contact costs several casts, so the early contacts lie far behind the latest hits. Compiled headless; run in Unity.
    /// </summary>
    public sealed class LandingPredictorLongSequenceTests : PhysicsWorldFixture
    {
        // The ball (radius 0.25) starts halfway between the floor top (y = 0) and the ceiling bottom (y = 3) moving down at 10 m/s:
        // 2.5 m, a quarter of a second, between contacts. 30 contacts take about 7.4 s, within the default 10 s horizon.
        const int k_Contacts = 30;

        [Test]
        public void PredictBounces_ThirtyContacts_EveryContactMapsToItsCollider()
        {
            BoxCollider2D floor = CreateBox("Floor", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            BoxCollider2D ceiling = CreateBox("Ceiling", new Vector2(0f, 3.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Ball", new Vector2(0f, 1.5f), new Vector2(0f, -10f), gravityScale: 0f);
            CircleCollider2D circle = AddCircle(predictor, 0.25f);
            circle.sharedMaterial = new PhysicsMaterial2D("Elastic") { friction = 0f, bounciness = 1f };
            Sync();

            var contacts = new BounceContact[LandingPredictor.MaxDrawnBounces + 1];
            BounceResult result = predictor.PredictBounces(contacts, k_Contacts);

            Assert.That(result.Count, Is.EqualTo(k_Contacts), $"status {result.Status}");
            for (int k = 0; k < result.Count; k++)
            {
                bool onFloor = k % 2 == 0;
                Assert.That(contacts[k].Contact.Normal.Y, Is.EqualTo(onFloor ? 1f : -1f).Within(1e-4f), $"contact {k}: normal");
                Collider2D expected = onFloor ? floor : ceiling;
                Assert.That(predictor.GetContactCollider(contacts[k]), Is.SameAs(expected), $"contact {k}: GetContactCollider");
                Assert.That(predictor.GetContactPrediction(contacts[k]).Collider, Is.SameAs(expected), $"contact {k}: GetContactPrediction");
            }
        }

        [Test]
        public void PredictBounces_BufferLargerThanTheDrawnBounces_KeepsEveryCollider()
        {
            BoxCollider2D floor = CreateBox("Floor", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            BoxCollider2D ceiling = CreateBox("Ceiling", new Vector2(0f, 2.25f), new Vector2(20f, 1f));
            // A 1.25 m gap (1.75 − 2·0.25) at 20 m/s: 80 contacts take 5 s.
            LandingPredictor predictor = CreateBody("Ball", new Vector2(0f, 0.875f), new Vector2(0f, -20f), gravityScale: 0f);
            CircleCollider2D circle = AddCircle(predictor, 0.25f);
            circle.sharedMaterial = new PhysicsMaterial2D("Elastic") { friction = 0f, bounciness = 1f };
            Sync();
            const int many = LandingPredictor.MaxDrawnBounces + 16;

            var contacts = new BounceContact[many];
            BounceResult result = predictor.PredictBounces(contacts, many);

            Assert.That(result.Count, Is.EqualTo(many), $"status {result.Status}");
            for (int k = 0; k < result.Count; k++)
                Assert.That(predictor.GetContactCollider(contacts[k]), Is.SameAs(k % 2 == 0 ? floor : ceiling), $"contact {k}");
        }
    }
}
