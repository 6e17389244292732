using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// A ray probe whose origin lies inside a collider: the contact goes on the collider's nearest face (its normal, the origin
    /// projected onto it), as Box2D separates a point from a polygon, not at the origin inside. Truth: the twin's Box2D says
    /// where the body rests; the face is the ground box's top, y = 0.
    /// </summary>
    public sealed class InsideColliderTests : PhysicsWorldFixture
    {
        [TestCase(true, TestName = "RayFootSunkIntoGround_BodyResting_ContactOnTheTopFace_QueriesStartInCollidersOn")]
        [TestCase(false, TestName = "RayFootSunkIntoGround_BodyResting_ContactOnTheTopFace_QueriesStartInCollidersOff")]
        public void RayFootSunkIntoGround_BodyResting_ContactOnTheTopFace(bool queriesStartInColliders)
        {
            Physics2D.queriesStartInColliders = queriesStartInColliders;
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.51f), Vector2.zero);
            CircleCollider2D circle = AddCircle(predictor, 0.5f);
            predictor.CastShape = CastShape.Ray;
            predictor.ProbeOffset = new Vector2(0f, -0.55f); // the foot, 5 cm below the circle's bottom
            Sync();
            for (int i = 0; i < 30; i++)
                Physics2D.Simulate(Step);
            Assert.That(circle.IsTouching(ground), Is.True, "the engine: the body rests on the ground");
            float foot = predictor.Body.position.y - 0.55f;
            Assert.That(foot, Is.LessThan(-Physics2D.defaultContactOffset), "the foot lies inside the ground, below its skin");

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(prediction.Status, Is.EqualTo(LandingStatus.StartedInside), $"collider {prediction.Collider}");
            Assert.That(prediction.Collider, Is.SameAs(ground));
            Assert.That(prediction.Normal.y, Is.EqualTo(1f).Within(1e-4f), "the top face");
            Assert.That(prediction.Point.y, Is.EqualTo(0f).Within(1e-4f), "on the top face, above the foot");
            Assert.That(prediction.Point.x, Is.EqualTo(predictor.Body.position.x).Within(1e-4f), "straight above the foot");
        }
    }
}
