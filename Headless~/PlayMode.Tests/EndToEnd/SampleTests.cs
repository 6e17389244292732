using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Touchdown.Samples.LandingLegs;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>The Landing Legs sample played on the twin: the auto-jumping character, its rig and its order against 2D IK.</summary>
    public sealed class SampleTests
    {
        const int k_Frames = 500; // 10 s at one 0.02 s fixed step per frame

        [Test]
        public void Demo_AutoJump_CharacterJumpsAndLandsRepeatedly()
        {
            var run = new DemoRun();
            run.Run(k_Frames);

            Assert.That(run.Rig, Is.Not.Null, "the demo built a character with a rig");
            int takeOffs = 0;
            for (int i = 1; i < run.Frames.Count; i++)
            {
                bool grounded = run.Frames[i - 1].Prediction.Status == LandingStatus.StartedInside;
                if (grounded && run.Frames[i].Body.y > run.Frames[i - 1].Body.y + 0.05f)
                    takeOffs++;
            }
            Assert.That(takeOffs, Is.GreaterThanOrEqualTo(3), "auto-jump hops");
            Assert.That(run.Contacts.Entries.Count, Is.GreaterThanOrEqualTo(3), "landings (OnCollisionEnter2D)");
            Assert.That(LogCapture.Entries.Where(e => e.Kind == LogKind.Exception || e.Kind == LogKind.Warning).ToList(), Is.Empty);
        }

        /// <summary>
        /// Before every touchdown the legs already stand on the prediction: in the frame before the engine's OnCollisionEnter2D the
        /// IK weight is (nearly) 1, each ankle is on its target (the two-bone IK reached it), the targets lie around the predicted
        /// contact (half the stance width plus the ankle height, plus 5 cm), and the predicted contact is where the engine touched.
        /// </summary>
        [Test]
        public void Demo_EveryTouchdown_FeetReachThePredictedContactBeforehand()
        {
            var run = new DemoRun();
            run.Run(k_Frames);

            int checkedLandings = 0;
            foreach (ContactRecorder.Entry landing in run.Contacts.Entries)
            {
                int before = run.Frames.FindLastIndex(f => f.FixedSteps < landing.Step);
                if (before < 1 || landing.Normal.y < 0.64f)
                    continue; // the first drop onto the start, or a wall
                DemoRun.FrameState f = run.Frames[before];
                if (f.Prediction.Status != LandingStatus.Landed)
                    continue; // stepped off a ledge without a flight
                checkedLandings++;
                string where = $"landing at step {landing.Step}, {landing.Point}";
                Assert.That(f.Weight, Is.GreaterThan(0.9f), where);
                Assert.That((f.FrontFoot - f.FrontTarget).magnitude, Is.LessThan(0.01f), "front ankle on its target, " + where);
                Assert.That((f.BackFoot - f.BackTarget).magnitude, Is.LessThan(0.01f), "back ankle on its target, " + where);
                float reach = 0.5f * run.Rig.FootSettings.StanceWidth + run.Rig.LegSettings.AnkleHeight + 0.05f;
                Assert.That((f.FrontTarget - f.Prediction.Point).magnitude, Is.LessThan(reach), "front target near the prediction, " + where);
                Assert.That((f.BackTarget - f.Prediction.Point).magnitude, Is.LessThan(reach), "back target near the prediction, " + where);
                Assert.That((f.Prediction.Point - landing.Point).magnitude, Is.LessThan(0.2f), "prediction near the engine's contact, " + where);
            }
            Assert.That(checkedLandings, Is.GreaterThanOrEqualTo(3));
        }

        /// <summary>
        /// The scene as the Editor shows it before Play: the authored level (one ground profile, three stairs) and the character
        /// with its predictor, controller and rig wired to its bones, with the settings' one source of defaults and no art yet.
        /// </summary>
        [Test]
        public void Scene_BeforePlay_HoldsTheAuthoredLevelAndConfiguredCharacter()
        {
            DemoRun.LoadScene();

            LandingLegRig rig = Single<LandingLegRig>();
            Assert.That(rig.Predictor, Is.SameAs(rig.GetComponent<LandingPredictor>()), "the rig follows the character's own predictor");
            Assert.That(rig.GetComponent<LandingLegsCharacter>(), Is.Not.Null);
            Assert.That(rig.FootSettings, Is.EqualTo(Touchdown.Samples.LandingLegs.Animation.LandingFootSettings.Default));
            Assert.That(rig.LegSettings, Is.EqualTo(Touchdown.Samples.LandingLegs.Animation.LandingLegSettings.Default));
            foreach (LegChain leg in new[] { rig.FrontLeg, rig.BackLeg })
            {
                Assert.That(leg.IsComplete, Is.True);
                Assert.That(leg.Foot.IsChildOf(leg.Knee) && leg.Knee.IsChildOf(leg.Hip) && leg.Hip.IsChildOf(rig.Pelvis), Is.True,
                    "pelvis → hip → knee → foot");
                // Rest pose: both bones 0.44 m (√(0.131² + 0.42²)), the ankle 0.84 m under the hip.
                Assert.That(((Vector2)(leg.Knee.position - leg.Hip.position)).magnitude, Is.EqualTo(0.44f).Within(1e-3f));
                Assert.That(((Vector2)(leg.Foot.position - leg.Knee.position)).magnitude, Is.EqualTo(0.44f).Within(1e-3f));
                Assert.That(leg.Hip.position.y - leg.Foot.position.y, Is.EqualTo(0.84f).Within(1e-5f));
            }
            CapsuleCollider2D capsule = rig.GetComponent<CapsuleCollider2D>();
            Assert.That(capsule.size, Is.EqualTo(new Vector2(0.5f, 1.6f)));
            Assert.That(capsule.sharedMaterial.friction, Is.EqualTo(1f), "the grip material asset, referenced by guid");
            Assert.That(rig.GetComponent<Rigidbody2D>().freezeRotation, Is.True);

            EdgeCollider2D ground = Single<EdgeCollider2D>();
            Assert.That(ground.points.Length, Is.EqualTo(19));
            Assert.That(SceneGraph.Objects.Count(o => o.GetComponent<BoxCollider2D>() != null), Is.EqualTo(3), "three stairs");
            Assert.That(SceneGraph.Objects.Count(o => o.GetComponent<MeshRenderer>() != null || o.GetComponent<LineRenderer>() != null), Is.Zero,
                "art is added when the scene plays, not stored in it");
        }

        /// <summary>
        /// In Edit mode the character's predictor shows its jump preview: the gizmo's path starts at the character and ends with
        /// the capsule touching the authored ground. Truth from geometry: at the end, the centre of the capsule's lower cap
        /// (0.55 m below the body's centre: half the 1.6 m height less the 0.25 m radius) is one radius from the ground polyline.
        /// </summary>
        [Test]
        public void Scene_EditMode_GizmoPreviewsTheJumpOntoTheAuthoredGround()
        {
            EditorCalls.IsPlaying = false;
            DemoRun.LoadScene();
            LandingPredictor predictor = Single<LandingPredictor>();
            Vector2[] ground = Single<EdgeCollider2D>().points;

            List<DrawCall> path = GizmoDraw.Selected(predictor).FindAll(c => c.Source == DrawSource.Gizmos);

            Assert.That(path.Count, Is.GreaterThan(10), "a path is drawn");
            Assert.That(((Vector2)path[0].From - (Vector2)predictor.transform.position).magnitude, Is.LessThan(1e-4f), "it starts at the character");
            int last = 0; // the path is the line strip that starts there (the contact marker follows it)
            while (last + 1 < path.Count && path[last + 1].From == path[last].To)
                last++;
            // The strip runs through the body's centre positions and ends with a spoke from the landing centre to the contact.
            Vector2 contact = path[last].To, centre = path[last].From;
            Assert.That(centre.x - path[0].From.x, Is.GreaterThan(1f), "the preview jumps forward");
            Assert.That(DistanceToPolyline(contact, ground), Is.LessThan(1e-3f), "the contact is on the authored ground");
            Vector2 lowerCap = centre - new Vector2(0f, 0.55f);
            Assert.That(DistanceToPolyline(lowerCap, ground), Is.EqualTo(0.25f).Within(0.02f), "the capsule touches the ground there");
        }

        static float DistanceToPolyline(Vector2 p, Vector2[] points)
        {
            float best = float.PositiveInfinity;
            for (int i = 0; i + 1 < points.Length; i++)
            {
                Vector2 a = points[i], ab = points[i + 1] - a;
                float t = System.Math.Clamp(Vector2.Dot(p - a, ab) / Vector2.Dot(ab, ab), 0f, 1f);
                best = System.Math.Min(best, (p - (a + ab * t)).magnitude);
            }
            return best;
        }

        static T Single<T>() where T : Component
        {
            List<T> found = SceneGraph.Objects.Select(o => o.GetComponent<T>()).Where(c => c != null).ToList();
            Assert.That(found, Has.Count.EqualTo(1), typeof(T).Name);
            return found[0];
        }

        [Test]
        public void Demo_PhysicsSceneInvalid_RigAndPredictorLogNoException()
        {
            var run = new DemoRun();
            run.Run(100, beforeFirstFrame: () => SceneGraph.PhysicsSceneInvalid = true);

            Assert.That(LogCapture.Entries.Where(e => e.Kind == LogKind.Exception).ToList(), Is.Empty);
            Assert.That(run.Frames.FindAll(f => f.Prediction.Status == LandingStatus.Landed || f.Prediction.Status == LandingStatus.StartedInside),
                Is.Not.Empty, "predictions still found the ground through the default physics scene");
        }

        /// <summary>
        /// A stand-in for IKManager2D at its newer order −10, created before the rig (so an equal order would run it first): in
        /// LateUpdate it must already see the target the rig set in this frame.
        /// </summary>
        [Test]
        public void Demo_IKManagerAtMinus10_SeesTheTargetsTheRigSetThisFrame()
        {
            var ik = new GameObject("IK Manager").AddComponent<IKManagerStandIn>();
            var run = new DemoRun();
            run.Run(200);

            ik.Stop = true;
            Assert.That(ik.Seen.Count, Is.GreaterThan(100));
            for (int i = 0; i < ik.Seen.Count && i < run.Frames.Count; i++)
                Assert.That(ik.Seen[i], Is.EqualTo(run.Frames[run.Frames.Count - ik.Seen.Count + i].FrontTarget), $"frame {i}");
        }

        [DefaultExecutionOrder(-10)]
        sealed class IKManagerStandIn : MonoBehaviour
        {
            public readonly List<Vector2> Seen = new List<Vector2>();
            public bool Stop;
            LandingLegRig m_Rig;

            void LateUpdate()
            {
                if (Stop)
                    return;
                if (m_Rig == null)
                {
                    foreach (GameObject go in SceneGraph.Objects)
                        m_Rig = m_Rig != null ? m_Rig : go.GetComponent<LandingLegRig>();
                    if (m_Rig == null)
                        return;
                }
                Seen.Add(m_Rig.FrontTarget);
            }
        }
    }
}
