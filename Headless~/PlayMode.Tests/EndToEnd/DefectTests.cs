using System;
using NUnit.Framework;
using Touchdown.Samples.LandingLegs;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The three runtime defects of the Unity API audit, each against the twin: an invalid physics scene, the one-way platform's
    /// solid direction and arc, and the sample rig's execution order against IKManager2D's.
    /// </summary>
    public sealed class DefectTests : PhysicsWorldFixture
    {
        [Test]
        public void GetPhysicsScene2D_SceneWithInvalidPhysicsScene_ThrowsAsUnityDoes()
        {
            GameObject go = Create("Any", Vector2.zero);
            SceneGraph.PhysicsSceneInvalid = true;

            var thrown = Assert.Throws<Exception>(() => go.scene.GetPhysicsScene2D());
            Assert.That(thrown.Message, Is.EqualTo("The physics scene associated with the Unity scene is invalid."));
            Assert.Throws<ArgumentException>(() => default(UnityEngine.SceneManagement.Scene).GetPhysicsScene2D());
        }

        [Test]
        public void TryPredictLanding_InvalidPhysicsScene_FallsBackToTheDefaultSceneWithoutThrowing()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            AddCircle(predictor, 0.5f);
            Sync();
            SceneGraph.PhysicsSceneInvalid = true;

            bool landed = false;
            LandingPrediction prediction = default;
            Assert.That(() => landed = predictor.TryPredictLanding(out prediction), Throws.Nothing);
            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(ground));
        }

        /// <summary>
        /// A platform mirrored in X and turned by rotationalOffset 60°: Unity's solid direction is
        /// TransformVector(sin(−60°), cos(−60°)) = (+0.87, 0.5) (up-right), where turning transform.up would give (−0.87, 0.5).
        /// A body arriving from the right hits the platform's right face (normal +X, 30° from the solid direction, inside the 90° arc):
        /// the engine collides, and the prediction must too.
        /// </summary>
        [Test]
        public void MirroredOneWayPlatform_SideHitInsideTheArc_PredictedAsTheEngineCollides()
        {
            CreateBox("Ground", new Vector2(0f, -5.5f), new Vector2(40f, 1f));
            BoxCollider2D platform = CreateOneWayPlatform("Platform", new Vector2(0f, 0f), new Vector2(2f, 2f));
            platform.transform.localScale = new Vector3(-1f, 1f, 1f);
            PlatformEffector2D effector = platform.GetComponent<PlatformEffector2D>();
            effector.rotationalOffset = 60f;
            effector.surfaceArc = 90f;
            LandingPredictor predictor = CreateBody("Body", new Vector2(3f, 0.2f), new Vector2(-6f, 0f), gravityScale: 0.2f);
            CircleCollider2D body = AddCircle(predictor, 0.3f);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);
            int touched = SimulateUntilTouching(body, platform, 200);

            Assert.That(touched, Is.GreaterThan(0), "the engine: the body hits the platform's right face");
            Assert.That(prediction.Collider, Is.SameAs(platform), $"status {prediction.Status}, surface {prediction.Surface}");
            Assert.That(prediction.Normal.x, Is.EqualTo(1f).Within(1e-3f));
        }

        /// <summary>surfaceArc 400 is clamped to 360: the platform is solid from every side, also from below.</summary>
        [Test]
        public void OneWayPlatform_SurfaceArcAbove360_ClampedSoAJumpFromBelowHitsTheUnderside()
        {
            BoxCollider2D platform = CreateOneWayPlatform("Platform", new Vector2(0f, 2.25f), new Vector2(4f, 0.5f));
            platform.GetComponent<PlatformEffector2D>().surfaceArc = 400f;
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.5f), new Vector2(0f, 9f));
            CircleCollider2D body = AddCircle(predictor, 0.5f);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);
            int touched = SimulateUntilTouching(body, platform, 200);

            Assert.That(touched, Is.GreaterThan(0), "the engine: the body hits the underside");
            Assert.That(prediction.Collider, Is.SameAs(platform), $"status {prediction.Status}");
            Assert.That(prediction.Surface, Is.EqualTo(SurfaceKind.Ceiling));
            Assert.That(touched, Is.EqualTo(prediction.Step), "the engine registers the contact during Simulate call Step");
        }

        [Test]
        public void LandingLegRig_ExecutionOrder_StrictlyBeforeEveryIKManager2DOrder()
        {
            // IKManager2D runs at −2 in 2D Animation 9 and at −10 in later versions; an equal order leaves the two unordered.
            Assert.That(Messages.OrderOf(typeof(LandingLegRig)), Is.EqualTo(LandingLegRig.ExecutionOrder));
            Assert.That(LandingLegRig.ExecutionOrder, Is.LessThan(-10));
            Assert.That(LandingLegRig.ExecutionOrder, Is.LessThan(-2));
        }
    }
}
