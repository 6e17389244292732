using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The prediction against the engine: for every CastShape, both collision detection modes and six surfaces, the predicted
    /// Step and Point must be the step and contact at which the twin's Box2D sends OnCollisionEnter2D. Step is the Simulate
    /// call during which the engine registers the contact, in the body's collision detection mode (how-it-works.md, "When the
    /// engine registers the contact"), so the message for Step i comes during Simulate call i. Point tolerance: one step's
    /// travel plus the contact offset. Truth is the engine: where the core's model of a mode differs, the case fails and says by how many steps.
    /// </summary>
    public sealed class LandingMatchesEngineTests : PhysicsWorldFixture
    {
        static IEnumerable<TestCaseData> Cases()
        {
            foreach (CastShape shape in (CastShape[])System.Enum.GetValues(typeof(CastShape)))
            {
                foreach (CollisionDetectionMode2D mode in new[] { CollisionDetectionMode2D.Continuous, CollisionDetectionMode2D.Discrete })
                {
                    foreach (LandingSurface surface in (LandingSurface[])System.Enum.GetValues(typeof(LandingSurface)))
                    {
                        if (shape == CastShape.Ray && surface == LandingSurface.Slope)
                            continue; // a foot ray meets a slope elsewhere than the body's circle does: not the same contact
                        yield return new TestCaseData(shape, mode, surface).SetName($"Landing_{shape}_{mode}_{surface}_StepAndPointMatchEnterMessage");
                    }
                }
            }
        }

        [TestCaseSource(nameof(Cases))]
        public void Landing_ShapeModeSurface_StepAndPointMatchEnterMessage(CastShape shape, CollisionDetectionMode2D mode, LandingSurface surface)
        {
            Collider2D expected = BuildSurface(surface, out Vector2 start, out Vector2 velocity);
            LandingPredictor predictor = CreateBody("Body", start, velocity);
            predictor.Body.collisionDetectionMode = mode;
            AddProbe(predictor, shape);
            if (surface == LandingSurface.OwnColliders)
                AddOwnColliders(predictor);
            ContactRecorder recorder = predictor.gameObject.AddComponent<ContactRecorder>();
            Sync();

            bool landed = predictor.TryPredictLanding(out LandingPrediction prediction);
            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(expected), "predicted collider");

            for (int call = 1; call <= MaxSimulatedSteps && recorder.Entries.Count == 0; call++)
            {
                recorder.CurrentStep = call;
                Physics2D.Simulate(Step);
            }
            Assert.That(recorder.Entries.Count, Is.GreaterThan(0), "the engine sent no OnCollisionEnter2D");
            ContactRecorder.Entry first = recorder.Entries[0];
            Assert.That(first.Other, Is.SameAs(expected), $"first contact with {first.Other.name}");
            Assert.That(first.Step, Is.EqualTo(prediction.Step),
                $"predicted step {prediction.Step} (t = {prediction.Time:F4} s); OnCollisionEnter2D during Simulate call {first.Step}");
            float tolerance = prediction.ImpactVelocity.magnitude * Step + Physics2D.defaultContactOffset;
            Assert.That((first.Point - prediction.Point).magnitude, Is.LessThanOrEqualTo(tolerance),
                $"predicted point {prediction.Point}, engine contact {first.Point}, tolerance {tolerance:F4}");
        }

        Collider2D BuildSurface(LandingSurface surface, out Vector2 start, out Vector2 velocity)
        {
            switch (surface)
            {
                case LandingSurface.Slope:
                    start = new Vector2(0f, 3.5f);
                    velocity = new Vector2(2f, 2f);
                    return CreateBox("Slope", new Vector2(3f, -1f), new Vector2(12f, 2f), 20f);
                case LandingSurface.OneWayFromAbove:
                    CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
                    start = new Vector2(0f, 4.5f);
                    velocity = new Vector2(0.5f, 0f);
                    return CreateOneWayPlatform("Platform", new Vector2(0f, 1.25f), new Vector2(4f, 0.5f));
                case LandingSurface.OneWayFromBelow:
                    start = new Vector2(0f, 0.5f);
                    velocity = new Vector2(0.3f, 9f);
                    return CreateOneWayPlatform("Platform", new Vector2(0f, 2.25f), new Vector2(4f, 0.5f));
                case LandingSurface.TriggerAbove:
                    BoxCollider2D trigger = CreateBox("Trigger", new Vector2(0f, 1.5f), new Vector2(4f, 0.5f));
                    trigger.isTrigger = true;
                    start = new Vector2(0f, 4f);
                    velocity = new Vector2(0.5f, 1f);
                    return CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
                default: // Flat, OwnColliders
                    start = new Vector2(0f, 3f);
                    velocity = new Vector2(2f, 3f);
                    return CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            }
        }

        static void AddProbe(LandingPredictor predictor, CastShape shape)
        {
            predictor.CastShape = shape;
            switch (shape)
            {
                case CastShape.Ray: // the foot of a circle body: meets flat ground when the circle does
                    AddCircle(predictor, 0.5f);
                    predictor.ProbeOffset = new Vector2(0f, -0.5f);
                    return;
                case CastShape.Circle:
                    AddCircle(predictor, 0.4f);
                    predictor.ProbeRadius = 0.4f;
                    return;
                case CastShape.Capsule:
                    AddCapsule(predictor, new Vector2(0.6f, 1.8f));
                    predictor.ProbeSize = new Vector2(0.6f, 1.8f);
                    predictor.CapsuleDirection = CapsuleDirection2D.Vertical;
                    return;
                case CastShape.Box:
                    BoxCollider2D box = predictor.gameObject.AddComponent<BoxCollider2D>();
                    box.size = new Vector2(0.8f, 1f);
                    predictor.ProbeSize = box.size;
                    return;
                default: // AttachedColliders
                    AddCapsule(predictor, new Vector2(0.6f, 1.8f));
                    return;
            }
        }

        // A trigger reaching well below the feet, and a second solid collider (a "hat") on a child: both the body's own.
        void AddOwnColliders(LandingPredictor predictor)
        {
            GameObject sensor = Create("Sensor", predictor.transform.position);
            sensor.transform.SetParent(predictor.transform, true);
            CircleCollider2D trigger = sensor.AddComponent<CircleCollider2D>();
            trigger.radius = 1.5f;
            trigger.isTrigger = true;
            GameObject hat = Create("Hat", (Vector2)predictor.transform.position + new Vector2(0f, 1.1f));
            hat.transform.SetParent(predictor.transform, true);
            hat.AddComponent<CircleCollider2D>().radius = 0.2f;
        }
    }
}
