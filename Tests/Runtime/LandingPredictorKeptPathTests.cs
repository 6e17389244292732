using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// The kept path (LastPath) survives setters that do not shape the path (update mode, imminent lead time, the Editor
    /// previews) and is dropped by one that does; preview vectors ignore non-finite values. Run in Unity (PlayMode).
    /// </summary>
    public sealed class LandingPredictorKeptPathTests : PhysicsWorldFixture
    {
        LandingPredictor PredictedBody()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), new Vector2(2f, 3f));
            AddCircle(predictor, 0.25f);
            predictor.UpdateMode = PredictionUpdateMode.Manual;
            Sync();
            Assert.That(predictor.TryPredictLanding(out LandingPrediction prediction), Is.True, $"status {prediction.Status}");
            Assert.That(predictor.LastPath.Length, Is.GreaterThan(2));
            return predictor;
        }

        [Test]
        public void SettersThatDoNotShapeThePath_KeepLastPath()
        {
            LandingPredictor predictor = PredictedBody();
            int kept = predictor.LastPath.Length;

            predictor.UpdateMode = PredictionUpdateMode.EveryFixedUpdate;
            predictor.ImminentLeadTime = 0.5f;
            predictor.PreviewBounces = 2;
            predictor.PreviewLaunchVelocity = new Vector2(-3f, 4f);
            predictor.PreviewJump = true;
            predictor.PreviewJumpTarget = new Vector2(2f, 1f);
            predictor.PreviewJumpConstraint = JumpConstraint.Speed(6f, true);

            Assert.That(predictor.LastPath.Length, Is.EqualTo(kept));
        }

        [Test]
        public void ASetterThatShapesThePath_DropsLastPath()
        {
            LandingPredictor predictor = PredictedBody();

            predictor.ProbeRadius = 0.5f;

            Assert.That(predictor.LastPath.Length, Is.EqualTo(0));
        }

        [Test]
        public void PreviewLaunchVelocity_NonFinite_KeepsThePreviousValue()
        {
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            predictor.PreviewLaunchVelocity = new Vector2(-3f, 4f);

            predictor.PreviewLaunchVelocity = new Vector2(float.NaN, 1f);
            predictor.PreviewLaunchVelocity = new Vector2(1f, float.NegativeInfinity);

            Assert.That(predictor.PreviewLaunchVelocity, Is.EqualTo(new Vector2(-3f, 4f)));
        }
    }
}
