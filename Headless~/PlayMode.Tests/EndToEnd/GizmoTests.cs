using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>The Scene-view gizmo, run by the twin's recorder: what it draws traces the predicted arc and marks the contact.</summary>
    public sealed class GizmoTests : PhysicsWorldFixture
    {
        [Test]
        public void Gizmo_BodyInFlight_LineStripTracesThePredictedArcAndEndsAtTheContact()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(-3f, 2f), new Vector2(3f, 5f));
            AddCircle(predictor, 0.5f);
            Sync();
            var arc = new Vector3[1024];
            predictor.TryPredictLanding(predictor.Body.position, predictor.Body.GetLinearVelocity(), out LandingPrediction prediction, arc, out int count);
            Assert.That(prediction.Status, Is.EqualTo(LandingStatus.Landed));

            List<DrawCall> calls = GizmoDraw.Selected(predictor);

            List<DrawCall> strip = calls.FindAll(c => c.Source == DrawSource.Gizmos);
            Assert.That(strip.Count, Is.GreaterThanOrEqualTo(count - 1));
            for (int i = 0; i + 1 < count; i++)
            {
                Assert.That((Vector2)strip[i].From, Is.EqualTo((Vector2)arc[i]), $"segment {i} starts on the arc");
                Assert.That((Vector2)strip[i].To, Is.EqualTo((Vector2)arc[i + 1]), $"segment {i} ends on the arc");
            }
            Assert.That(((Vector2)strip[count - 2].To - prediction.BodyPosition).magnitude, Is.LessThan(1e-4f), "the arc ends where the body lands");
            DrawCall launchRing = calls.Find(c => c.Source == DrawSource.Handles && c.Radius > 0f);
            Assert.That((Vector2)launchRing.From, Is.EqualTo((Vector2)arc[0]), "a ring at the launch");
            // The contact marker: a closed outline centred on the predicted point (the pad), drawn after the path.
            List<DrawCall> marker = strip.GetRange(count - 1, strip.Count - (count - 1));
            Assert.That(marker.Exists(c => ((Vector2)c.From - prediction.Point).magnitude < 0.5f), Is.True, "marker segments at the contact");
            Assert.That(calls.Exists(c => c.Source == DrawSource.Label && !string.IsNullOrEmpty(c.Text)), Is.True, "a label in the Repaint pass");
        }

        [Test]
        public void Gizmo_Drawing_RestoresGizmosColorAndMatrix()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 2f), new Vector2(1f, 2f));
            AddCircle(predictor, 0.5f);
            Sync();

            GizmoDraw.Selected(predictor);

            Assert.That(Gizmos.color, Is.EqualTo(Color.white));
            Assert.That(Gizmos.matrix, Is.EqualTo(Matrix4x4.identity));
        }
    }
}
