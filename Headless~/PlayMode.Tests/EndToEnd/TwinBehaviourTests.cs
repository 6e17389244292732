using System.Collections;
using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>The twin itself against the Scripting Reference: message order, execution order, transforms, destroy timing, coroutines.</summary>
    public sealed class TwinBehaviourTests
    {
        static readonly List<string> s_Log = new List<string>();

        [DefaultExecutionOrder(50)]
        sealed class Late : MonoBehaviour
        {
            void FixedUpdate() => s_Log.Add("Late.FixedUpdate");
            void Update() => s_Log.Add("Late.Update");
        }

        sealed class Lifecycle : MonoBehaviour
        {
            void Awake() => s_Log.Add("Awake");
            void OnEnable() => s_Log.Add("OnEnable");
            void Start() => s_Log.Add("Start");
            void FixedUpdate() => s_Log.Add("FixedUpdate");
            void OnCollisionEnter2D(Collision2D collision) => s_Log.Add("OnCollisionEnter2D");
            void Update() => s_Log.Add("Update");
            void LateUpdate() => s_Log.Add("LateUpdate");
            void OnDisable() => s_Log.Add("OnDisable");
            void OnDestroy() => s_Log.Add("OnDestroy");
        }

        [DefaultExecutionOrder(-50)]
        sealed class Early : MonoBehaviour
        {
            void FixedUpdate() => s_Log.Add("Early.FixedUpdate");
            void Update() => s_Log.Add("Early.Update");
        }

        [SetUp]
        public void ClearLog() => s_Log.Clear();

        [Test]
        public void Lifecycle_BodyLandingOnGround_MessagesInUnitysOrder()
        {
            var ground = new GameObject("Ground");
            ground.transform.position = new Vector3(0f, -0.5f, 0f);
            ground.AddComponent<BoxCollider2D>().size = new Vector2(10f, 1f);
            var go = new GameObject("Body");
            go.transform.position = new Vector3(0f, 0.505f, 0f); // inside the ground's 0.01 skin: touching from the first step
            go.AddComponent<Rigidbody2D>();
            go.AddComponent<CircleCollider2D>().radius = 0.5f;
            go.AddComponent<Lifecycle>();
            Assert.That(s_Log, Is.EqualTo(new[] { "Awake", "OnEnable" }), "AddComponent sends Awake and OnEnable at once");

            PlayerLoop.Frame();
            Object.Destroy(go);
            Assert.That(s_Log.Contains("OnDestroy"), Is.False, "Destroy waits for the end of the frame");
            PlayerLoop.Frame();

            Assert.That(s_Log, Is.EqualTo(new[]
            {
                "Awake", "OnEnable", "Start", "FixedUpdate", "OnCollisionEnter2D", "Update", "LateUpdate",
                "FixedUpdate", "Update", "LateUpdate", "OnDisable", "OnDestroy",
            }));
            Assert.That(go == null, Is.True, "a destroyed object equals null");
        }

        [Test]
        public void ExecutionOrder_DefaultExecutionOrderAttributes_SortEveryUpdate()
        {
            var go = new GameObject("Scripts");
            go.AddComponent<Late>();
            go.AddComponent<Early>();

            PlayerLoop.Frame();

            Assert.That(s_Log, Is.EqualTo(new[] { "Early.FixedUpdate", "Late.FixedUpdate", "Early.Update", "Late.Update" }));
        }

        [Test]
        public void Transform_ScaledRotatedParent_TransformPointAndVectorMatchClosedForm()
        {
            var parent = new GameObject("Parent").transform;
            parent.position = new Vector3(2f, 1f, 0f);
            parent.eulerAngles = new Vector3(0f, 0f, 90f);
            parent.localScale = new Vector3(2f, 3f, 1f);
            var child = new GameObject("Child").transform;
            child.SetParent(parent, false);
            child.localPosition = new Vector3(1f, 1f, 0f);

            // World = T(2, 1) · R(90°) · S(2, 3): (1, 1) → scaled (2, 3) → turned (−3, 2) → moved (−1, 3).
            AssertClose(child.position, new Vector3(-1f, 3f, 0f));
            AssertClose(parent.TransformVector(new Vector3(1f, 0f, 0f)), new Vector3(0f, 2f, 0f));
            AssertClose(parent.InverseTransformPoint(new Vector3(-1f, 3f, 0f)), new Vector3(1f, 1f, 0f));
            AssertClose(child.lossyScale, new Vector3(2f, 3f, 1f));
            Assert.That(child.eulerAngles.z, Is.EqualTo(90f).Within(1e-3f));
            Assert.That(child.IsChildOf(parent), Is.True);
        }

        [UnityTest]
        public IEnumerator Coroutine_YieldNullAndWaitForFixedUpdate_AdvanceFramesAndSteps()
        {
            int frames = PlayerLoop.FrameCount, steps = PlayerLoop.FixedStepCount;
            yield return null;
            Assert.That(PlayerLoop.FrameCount, Is.EqualTo(frames + 1));
            yield return new WaitForFixedUpdate();
            Assert.That(PlayerLoop.FixedStepCount, Is.EqualTo(steps + 2));
            Assert.That(Time.fixedTimeAsDouble, Is.EqualTo(2 * 0.02).Within(1e-9));
        }

        [Test]
        public void Queries_TransformMovedWithoutSync_SeenOnlyAfterSyncTransforms()
        {
            var box = new GameObject("Box");
            box.AddComponent<BoxCollider2D>();
            Physics2D.SyncTransforms();
            box.transform.position = new Vector3(5f, 0f, 0f);
            var hits = new RaycastHit2D[4];
            ContactFilter2D filter = new ContactFilter2D { useTriggers = true };

            int before = Physics2D.defaultPhysicsScene.Raycast(new Vector2(5f, 3f), Vector2.down, 10f, filter, hits);
            Physics2D.SyncTransforms();
            int after = Physics2D.defaultPhysicsScene.Raycast(new Vector2(5f, 3f), Vector2.down, 10f, filter, hits);

            Assert.That(before, Is.EqualTo(0), "autoSyncTransforms is off: the query sees the old pose");
            Assert.That(after, Is.EqualTo(1));
            Assert.That(hits[0].point.y, Is.EqualTo(0.5f).Within(1e-5f), "the box's top face, without Box2D's skin");
            Assert.That(hits[0].distance, Is.EqualTo(2.5f).Within(1e-5f));
        }

        [Test]
        public void EditorCalls_ResetAndOnValidate_ReachThePredictorAsTheInspectorDoes()
        {
            LandingPredictor predictor = new GameObject("Body").AddComponent<LandingPredictor>();
            predictor.CastShape = CastShape.Box;
            predictor.IncludeTriggers = true;

            Assert.That(EditorCalls.OnValidate(predictor), Is.True, "LandingPredictor has OnValidate");
            Assert.That(EditorCalls.Reset(predictor), Is.True, "LandingPredictor has Reset");

            Assert.That(predictor.CastShape, Is.EqualTo(CastShape.AttachedColliders), "Reset restored the default");
            Assert.That(predictor.IncludeTriggers, Is.False);
        }

        static void AssertClose(Vector3 actual, Vector3 expected)
        {
            Assert.That(actual.x, Is.EqualTo(expected.x).Within(1e-5f));
            Assert.That(actual.y, Is.EqualTo(expected.y).Within(1e-5f));
            Assert.That(actual.z, Is.EqualTo(expected.z).Within(1e-5f));
        }
    }
}
