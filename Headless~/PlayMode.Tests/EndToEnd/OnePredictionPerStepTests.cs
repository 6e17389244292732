using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// One prediction per body per physics step: under the player loop the predictor's FixedUpdate predicts, and the in-game arc
    /// renderer and the Scene-view gizmo draw its kept path (LastPath) without a single physics query of their own; in Edit mode
    /// only selected predictors predict, and transforms are synced once per repaint. The twin counts every physics query
    /// (PhysicsCallCounter).
    /// </summary>
    public sealed class OnePredictionPerStepTests
    {
        sealed class Scene
        {
            public LandingPredictor Predictor;
            public LandingArcRenderer Renderer;
            public LineRenderer Line;
        }

        static Scene Build(PredictionUpdateMode mode)
        {
            var ground = new GameObject("Ground");
            ground.transform.position = new Vector3(0f, -0.5f, 0f);
            ground.AddComponent<BoxCollider2D>().size = new Vector2(40f, 1f);
            var character = new GameObject("Character");
            character.transform.position = new Vector3(-4f, 3f, 0f);
            Rigidbody2D body = character.AddComponent<Rigidbody2D>();
            body.freezeRotation = true;
            body.SetLinearVelocity(new Vector2(3f, 5f));
            character.AddComponent<CircleCollider2D>().radius = 0.5f;
            var scene = new Scene { Predictor = character.AddComponent<LandingPredictor>() };
            scene.Predictor.UpdateMode = mode;
            var arc = new GameObject("Arc");
            scene.Line = arc.AddComponent<LineRenderer>();
            scene.Renderer = arc.AddComponent<LandingArcRenderer>();
            scene.Renderer.Predictor = scene.Predictor;
            scene.Renderer.MaxLinePoints = LandingArcRenderer.MaxPoints; // no thinning: the line is the path itself
            return scene;
        }

        // Queries made by the fixed steps of one frame and by the rest of the frame (Update, LateUpdate: the renderer).
        static void CountFrame(out int fixedStepQueries, out int restOfFrameQueries)
        {
            int atFixed = 0;
            System.Action afterFixed = () => atFixed = PhysicsCallCounter.Queries;
            PlayerLoop.AfterFixedStep += afterFixed;
            try
            {
                PhysicsCallCounter.Reset();
                PlayerLoop.Frame();
            }
            finally
            {
                PlayerLoop.AfterFixedStep -= afterFixed;
            }
            fixedStepQueries = atFixed;
            restOfFrameQueries = PhysicsCallCounter.Queries - atFixed;
        }

        [Test]
        public void PlayMode_EveryFixedUpdate_RendererAndGizmoReuseTheStepsPrediction()
        {
            Scene scene = Build(PredictionUpdateMode.EveryFixedUpdate);
            PlayerLoop.Frames(3);

            CountFrame(out int fixedStep, out int rest);
            PhysicsCallCounter.Reset();
            List<DrawCall> selected = GizmoDraw.Selected(scene.Predictor);
            List<DrawCall> unselected = GizmoDraw.Unselected(scene.Predictor);
            int gizmoQueries = PhysicsCallCounter.Queries;

            Assert.That(fixedStep, Is.GreaterThan(0), "the FixedUpdate prediction casts");
            Assert.That(rest, Is.EqualTo(0), "the arc renderer predicts nothing of its own");
            Assert.That(gizmoQueries, Is.EqualTo(0), "nor does the gizmo, selected or not");
            LandingPrediction last = scene.Predictor.LastPrediction;
            Assert.That(last.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(scene.Renderer.Prediction.Time, Is.EqualTo(last.Time), "the renderer shows LastPrediction");
            Vector3[] path = scene.Predictor.LastPath.ToArray();
            Assert.That(scene.Line.positionCount, Is.EqualTo(path.Length), "the line is LastPath, point for point");
            for (int i = 0; i < path.Length; i++)
                Assert.That(scene.Line.GetPosition(i), Is.EqualTo(path[i]), $"line point {i}");
            List<DrawCall> strip = selected.FindAll(c => c.Source == DrawSource.Gizmos);
            for (int i = 0; i + 1 < path.Length; i++)
                Assert.That(strip[i].From, Is.EqualTo(path[i]), $"gizmo segment {i} starts on LastPath");
            Assert.That(unselected.FindAll(c => c.Source == DrawSource.Gizmos).Count, Is.GreaterThanOrEqualTo(path.Length - 1),
                "an unselected predictor draws its kept path too");
        }

        [Test]
        public void PlayMode_ManualWithoutPrediction_RendererPredictsAndUnselectedGizmoDrawsNothing()
        {
            Scene scene = Build(PredictionUpdateMode.Manual);
            PlayerLoop.Frames(3);

            CountFrame(out int fixedStep, out int rest);
            PhysicsCallCounter.Reset();
            List<DrawCall> unselected = GizmoDraw.Unselected(scene.Predictor);
            int unselectedQueries = PhysicsCallCounter.Queries;
            GizmoDraw.Selected(scene.Predictor);
            int selectedQueries = PhysicsCallCounter.Queries - unselectedQueries;

            Assert.That(fixedStep, Is.EqualTo(0), "Manual: no FixedUpdate prediction");
            Assert.That(rest, Is.GreaterThan(0), "with no prediction of this step the renderer predicts itself");
            Assert.That(scene.Renderer.Prediction.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(unselectedQueries, Is.EqualTo(0));
            Assert.That(unselected, Is.Empty, "an unselected predictor without a current path draws nothing");
            Assert.That(selectedQueries, Is.GreaterThan(0), "a selected one predicts");
        }

        [Test]
        public void PlayMode_SettingChangedAfterThePrediction_RendererPredictsWithTheNewSettings()
        {
            Scene scene = Build(PredictionUpdateMode.EveryFixedUpdate);
            PlayerLoop.Frames(2);
            scene.Predictor.MaxGroundAngle = 30f; // after this step's prediction: its path is another settings' answer

            Assert.That(scene.Predictor.LastPath.Length, Is.EqualTo(0));
            PhysicsCallCounter.Reset();
            scene.Renderer.Refresh();
            Assert.That(PhysicsCallCounter.Queries, Is.GreaterThan(0));
        }

        [Test]
        public void EditMode_Gizmos_OnlySelectedPredictAndTransformsSyncOncePerRepaint()
        {
            Scene first = Build(PredictionUpdateMode.EveryFixedUpdate);
            Scene second = Build(PredictionUpdateMode.EveryFixedUpdate);
            second.Predictor.transform.position = new Vector3(4f, 3f, 0f);
            EditorCalls.IsPlaying = false;
            try
            {
                var unselected = new List<DrawCall>();
                PhysicsCallCounter.Reset();
                SceneViewCalls.Repaint(() => unselected.AddRange(GizmoDraw.Unselected(first.Predictor)));
                Assert.That(PhysicsCallCounter.Queries, Is.EqualTo(0), "unselected: no prediction in Edit mode");
                Assert.That(unselected, Is.Empty);

                var drawn = new List<DrawCall>();
                PhysicsCallCounter.Reset();
                SceneViewCalls.Repaint(() =>
                {
                    drawn.AddRange(GizmoDraw.Selected(first.Predictor));
                    drawn.AddRange(GizmoDraw.Selected(second.Predictor));
                });
                Assert.That(PhysicsCallCounter.Queries, Is.GreaterThan(0), "selected: the preview predicts");
                Assert.That(drawn.FindAll(c => c.Source == DrawSource.Gizmos), Is.Not.Empty);
                Assert.That(PhysicsCallCounter.SyncTransforms, Is.EqualTo(1), "two predictors, one repaint, one sync");

                PhysicsCallCounter.Reset();
                SceneViewCalls.Repaint(() => GizmoDraw.Selected(first.Predictor));
                Assert.That(PhysicsCallCounter.SyncTransforms, Is.EqualTo(1), "the next repaint syncs again");
            }
            finally
            {
                EditorCalls.IsPlaying = true;
            }
        }

        [Test]
        public void PathTruncated_ReachesTheUser_ForTheKeptPathAndForACallersArc()
        {
            Scene scene = Build(PredictionUpdateMode.Manual);
            LandingPredictor predictor = scene.Predictor;
            Physics2D.SyncTransforms();
            var shortArc = new Vector3[4];
            var longArc = new Vector3[512];

            predictor.TryPredictLanding(predictor.Body.position, new Vector2(3f, 5f), out LandingPrediction cut, shortArc, out int cutCount);
            predictor.TryPredictLanding(predictor.Body.position, new Vector2(3f, 5f), out LandingPrediction whole, longArc, out int wholeCount);

            Assert.That(cut.PathTruncated, Is.True);
            Assert.That(cutCount, Is.EqualTo(shortArc.Length));
            Assert.That(whole.PathTruncated, Is.False);
            Assert.That(wholeCount, Is.InRange(shortArc.Length + 1, longArc.Length - 1));

            // A flight longer than LastPath holds: nothing below, 10 000 steps searched, more points than MaxPathPoints.
            predictor.transform.position = new Vector3(100f, 3f, 0f);
            predictor.Body.position = new Vector2(100f, 3f);
            predictor.MaxTime = 300f;
            predictor.MaxSteps = 10_000;
            Physics2D.SyncTransforms();
            predictor.TryPredictLanding(out LandingPrediction far);

            Assert.That(far.Status, Is.EqualTo(LandingStatus.NoLanding));
            Assert.That(far.PathTruncated, Is.True);
            Assert.That(predictor.LastPath.Length, Is.EqualTo(LandingPredictor.MaxPathPoints));
        }
    }
}
