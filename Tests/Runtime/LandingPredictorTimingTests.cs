using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>LandingPredicted, TimeToLand and the box probe against physics. Compiled headless; run in Unity.</summary>
    public sealed class LandingPredictorTimingTests : PhysicsWorldFixture
    {
        [Test]
        public void LandingPredicted_BodyPrediction_RaisedWithTheSamePrediction()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), new Vector2(1f, 2f));
            AddCircle(predictor, 0.5f);
            int raised = 0;
            LandingPrediction seen = default;
            predictor.LandingPredicted += p => { raised++; seen = p; };
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);
            predictor.TryPredictLanding(new Vector2(0f, 5f), Vector2.zero, out _); // a what-if launch raises nothing

            Assert.That(raised, Is.EqualTo(1));
            Assert.That(seen.Time, Is.EqualTo(prediction.Time));
            Assert.That(seen.Step, Is.EqualTo(prediction.Step));
        }

        [Test]
        public void Step_AfterSimulatingKSteps_PredictionCountsDownByK()
        {
            // Predicting again after k physics steps must land on the same physics step, k fewer steps from now:
            // the prediction replays the engine, so it stays consistent with the engine as the flight goes on.
            // (TimeToLand itself reads Time.fixedTimeAsDouble, which Physics2D.Simulate does not advance.)
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 4f), new Vector2(1.5f, 3f));
            AddCircle(predictor, 0.5f);
            Sync();
            predictor.TryPredictLanding(out LandingPrediction first);
            Assert.That(first.HasLanded, Is.True, $"status {first.Status}");

            const int k = 10;
            for (int i = 0; i < k; i++)
                Physics2D.Simulate(Step);
            predictor.TryPredictLanding(out LandingPrediction later);

            Assert.That(later.Step, Is.EqualTo(first.Step - k), "same physics step, k steps closer");
            Assert.That(later.Time, Is.EqualTo(first.Time - k * Step).Within(Step * 0.01f), "tolerance: 1 % of a step (float replay)");
        }

        [Test]
        public void BoxProbe_BoxBodyDropOntoBox_FirstTouchInThePredictedStep()
        {
            // Box2D gives every polygon a skin, so two boxes touch when their cores come within the SUM of both skins
            // (2 × defaultContactOffset); a Box probe predicts with that skin. A Discrete body (the default) is registered by
            // the collide phase of the step after the first pose within it: the predicted step itself.
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 2.5f), new Vector2(0.5f, 0f));
            BoxCollider2D body = predictor.gameObject.AddComponent<BoxCollider2D>();
            body.size = new Vector2(0.8f, 1f);
            predictor.CastShape = CastShape.Box;
            predictor.ProbeSize = body.size;
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);
            int touched = SimulateUntilTouching(body, ground);

            Assert.That(prediction.HasLanded, Is.True, $"status {prediction.Status}");
            Assert.That(touched, Is.EqualTo(prediction.Step), $"predicted step {prediction.Step}, first touching Simulate call {touched}");
        }
    }
}
