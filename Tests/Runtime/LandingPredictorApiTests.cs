using System.Collections;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using UnityEngine.TestTools.Constraints;
using Is = UnityEngine.TestTools.Constraints.Is;

namespace Touchdown.Tests
{
    /// <summary>The script API: predictions without a body, what-if launches, events, allocation, update mode. Compiled headless; run in Unity.</summary>
    public sealed class LandingPredictorApiTests : PhysicsWorldFixture
    {
        [Test]
        public void NoRigidbody_PredictFromBody_ReportsInvalidLaunch()
        {
            LandingPredictor predictor = Create("Marker", new Vector2(0f, 3f)).AddComponent<LandingPredictor>();

            bool landed = predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(landed, Is.False);
            Assert.That(prediction.Status, Is.EqualTo(LandingStatus.InvalidLaunch));
        }

        [Test]
        public void NoRigidbody_ExplicitDropWithRay_StepMatchesBox2DRecurrence()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = Create("Marker", Vector2.zero).AddComponent<LandingPredictor>();
            predictor.CastShape = CastShape.Ray;
            Sync();

            bool landed = predictor.TryPredictLanding(new Vector2(0f, 3f), Vector2.zero, out LandingPrediction prediction);

            // The ray is inflated by the contact offset. Without a Rigidbody2D the prediction takes Unity's default, Discrete: the
            // collide phase of the step after the first pose within that offset of y = 0 registers it.
            int within = LandingPredictorContactTests.FirstStepAtOrBelow(3.0, 0.0, Gravity.y, Step, 0.0, Physics2D.defaultContactOffset);
            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(ground));
            Assert.That(prediction.Step, Is.EqualTo(within + 1));
            Assert.That(prediction.Time, Is.EqualTo(within * Step).Within(1e-5f), "the instant of the pose the engine registers");
        }

        [Test]
        public void ExplicitLaunch_AfterBodyPrediction_LeavesLastPredictionAlone()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            AddCircle(predictor, 0.5f);
            Sync();
            predictor.TryPredictLanding(out LandingPrediction fromBody);

            predictor.TryPredictLanding(new Vector2(0f, 6f), new Vector2(0f, 5f), out LandingPrediction hypothetical);

            Assert.That(hypothetical.Time, Is.GreaterThan(fromBody.Time), "the what-if launch is higher and faster upward");
            Assert.That(predictor.LastPrediction.Time, Is.EqualTo(fromBody.Time));
        }

        [Test]
        public void LastPath_DropOntoGround_EndsAtTheLandingPosition()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), new Vector2(2f, 0f));
            AddCircle(predictor, 0.5f);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Vector3[] path = predictor.LastPath.ToArray();
            // Fall from 3 to the ground at 0.5 (circle radius): about √(2·2.5/9.81) ≈ 0.71 s, some 36 steps of 0.02 s.
            Assert.That(path.Length, Is.InRange(30, 45), $"status {prediction.Status}");
            Assert.That(prediction.PathTruncated, Is.False);
            Assert.That(path[0].y, Is.EqualTo(3f).Within(1e-4f), "starts at the body");
            Vector2 last = path[path.Length - 1];
            Assert.That((last - prediction.BodyPosition).magnitude, Is.LessThan(1e-4f), "ends where the body lands");
        }

        [Test]
        public void LandingImminent_FallingBodyPredictedEveryStep_FiresOnce()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 6f), Vector2.zero);
            CircleCollider2D circle = AddCircle(predictor, 0.5f);
            predictor.ImminentLeadTime = 0.2f;
            int fired = 0;
            float timeWhenFired = float.NaN;
            predictor.LandingImminent += p => { fired++; timeWhenFired = p.Time; };
            Sync();

            for (int i = 0; i < MaxSimulatedSteps && !circle.IsTouching(ground); i++)
            {
                predictor.TryPredictLanding(out _);
                Physics2D.Simulate(Step);
            }

            Assert.That(fired, Is.EqualTo(1));
            Assert.That(timeWhenFired, Is.LessThanOrEqualTo(0.2f));
        }

        [Test]
        public void TryPredictLanding_AfterWarmUp_AllocatesNoGCMemory()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), new Vector2(2f, 4f));
            AddCircle(predictor, 0.5f);
            var arc = new Vector3[128];
            Sync();
            predictor.TryPredictLanding(out _);
            predictor.TryPredictLanding(predictor.Body.position, new Vector2(1f, 2f), out _, arc, out _);

            Assert.That(() => { predictor.TryPredictLanding(out _); }, Is.Not.AllocatingGCMemory());
            Assert.That(() => { predictor.TryPredictLanding(predictor.Body.position, new Vector2(1f, 2f), out _, arc, out _); }, Is.Not.AllocatingGCMemory());
        }

        [UnityTest]
        public IEnumerator EveryFixedUpdateMode_BodyAboveGround_RefreshesLastPrediction()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            AddCircle(predictor, 0.5f);
            predictor.UpdateMode = PredictionUpdateMode.EveryFixedUpdate;
            Sync();

            yield return new WaitForFixedUpdate();

            Assert.That(predictor.LastPrediction.Status, Is.EqualTo(LandingStatus.Landed));
        }
    }
}
