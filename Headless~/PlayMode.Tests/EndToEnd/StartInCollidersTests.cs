using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// Physics2D.queriesStartInColliders off, with both readings of what Unity leaves unsaid (whether it also hides the colliders a
    /// shape cast starts in: PhysicsSwitches.ShapeCastsHonourStartInColliders). The package reads the setting and never changes it;
    /// its predictions must agree with the engine either way.
    /// </summary>
    public sealed class StartInCollidersTests : PhysicsWorldFixture
    {
        static IEnumerable<TestCaseData> Modes()
        {
            foreach (bool honour in new[] { true, false })
            {
                foreach (CastShape shape in new[] { CastShape.Circle, CastShape.AttachedColliders, CastShape.Ray })
                    yield return new TestCaseData(shape, honour).SetName($"QueriesStartInCollidersOff_{shape}_ShapeCastsHonour{honour}_DropMatchesEngine");
            }
        }

        [TestCaseSource(nameof(Modes))]
        public void QueriesStartInCollidersOff_Drop_MatchesEngine(CastShape shape, bool shapeCastsHonour)
        {
            PhysicsSwitches.ShapeCastsHonourStartInColliders = shapeCastsHonour;
            Physics2D.queriesStartInColliders = false;
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), new Vector2(1f, 1f));
            CircleCollider2D circle = AddCircle(predictor, 0.5f);
            predictor.CastShape = shape;
            predictor.ProbeRadius = 0.5f;
            predictor.ProbeOffset = shape == CastShape.Ray ? new Vector2(0f, -0.5f) : Vector2.zero;
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);
            int touched = SimulateUntilTouching(circle, ground);

            Assert.That(prediction.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(prediction.Collider, Is.SameAs(ground));
            Assert.That(touched, Is.EqualTo(prediction.Step), "OnCollisionEnter2D during Simulate call Step");
        }

        [TestCase(true, TestName = "QueriesStartInCollidersOff_RestingBody_ShapeCastsHonourTrue_ReportsContactOrDueLanding")]
        [TestCase(false, TestName = "QueriesStartInCollidersOff_RestingBody_ShapeCastsHonourFalse_ReportsContactOrDueLanding")]
        public void QueriesStartInCollidersOff_RestingBody_ReportsContactOrDueLanding(bool shapeCastsHonour)
        {
            PhysicsSwitches.ShapeCastsHonourStartInColliders = shapeCastsHonour;
            Physics2D.queriesStartInColliders = false;
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.505f), Vector2.zero);
            CircleCollider2D circle = AddCircle(predictor, 0.5f);
            Sync();
            for (int i = 0; i < 30; i++)
                Physics2D.Simulate(Step);
            Assert.That(circle.IsTouching(ground), Is.True, "the engine: the body rests on the ground");

            predictor.TryPredictLanding(out LandingPrediction prediction);

            bool contact = prediction.Status == LandingStatus.StartedInside
                || (prediction.Status == LandingStatus.Landed && prediction.Time <= Step && prediction.Collider == ground);
            Assert.That(contact, Is.True, $"status {prediction.Status}, time {prediction.Time}, collider {prediction.Collider}");
        }
    }
}
