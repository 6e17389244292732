using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The prediction on PolygonCollider2D ground against the engine: a concave terrain outline (decomposed into several Box2D
    /// polygons) landed on its flat part, and a hill whose 20° face is landed on, for every CastShape (a foot ray only on the flat:
    /// on a slope it meets the face elsewhere than the body's circle does) in Continuous and Discrete mode. The predicted Step
    /// must be the Simulate call during which the twin's Box2D sends OnCollisionEnter2D (the documented registration step) and the
    /// point its contact, within one step's travel plus the contact offset.
    /// </summary>
    public sealed class PolygonGroundTests : PhysicsWorldFixture
    {
        static IEnumerable<TestCaseData> Cases()
        {
            foreach (CastShape shape in (CastShape[])System.Enum.GetValues(typeof(CastShape)))
            {
                foreach (CollisionDetectionMode2D mode in new[] { CollisionDetectionMode2D.Continuous, CollisionDetectionMode2D.Discrete })
                {
                    foreach (bool hill in new[] { false, true })
                    {
                        if (hill && shape == CastShape.Ray)
                            continue;
                        string ground = hill ? "HillFace" : "ConcaveTerrain";
                        yield return new TestCaseData(shape, mode, hill).SetName($"PolygonGround_{shape}_{mode}_{ground}_StepAndPointMatchEnterMessage");
                    }
                }
            }
        }

        [TestCaseSource(nameof(Cases))]
        public void PolygonGround_ShapeMode_StepAndPointMatchEnterMessage(CastShape shape, CollisionDetectionMode2D mode, bool hill)
        {
            PolygonCollider2D ground = hill ? CreateHill() : CreateConcaveTerrain();
            Vector2 start = hill ? new Vector2(-1f, 4f) : new Vector2(0f, 3f);
            Vector2 velocity = hill ? new Vector2(1.5f, 1.5f) : new Vector2(2f, 3f);
            LandingPredictor predictor = CreateBody("Body", start, velocity);
            predictor.Body.collisionDetectionMode = mode;
            AddProbe(predictor, shape);
            ContactRecorder recorder = predictor.gameObject.AddComponent<ContactRecorder>();
            Sync();

            bool landed = predictor.TryPredictLanding(out LandingPrediction prediction);
            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(ground), "predicted collider");

            for (int call = 1; call <= MaxSimulatedSteps && recorder.Entries.Count == 0; call++)
            {
                recorder.CurrentStep = call;
                Physics2D.Simulate(Step);
            }
            Assert.That(recorder.Entries.Count, Is.GreaterThan(0), "the engine sent no OnCollisionEnter2D");
            ContactRecorder.Entry first = recorder.Entries[0];
            Assert.That(first.Other, Is.SameAs(ground), $"first contact with {first.Other.name}");
            Assert.That(first.Step, Is.EqualTo(prediction.Step),
                $"predicted step {prediction.Step} (t = {prediction.Time:F4} s); OnCollisionEnter2D during Simulate call {first.Step}");
            float tolerance = prediction.ImpactVelocity.magnitude * Step + Physics2D.defaultContactOffset;
            Assert.That((first.Point - prediction.Point).magnitude, Is.LessThanOrEqualTo(tolerance),
                $"predicted point {prediction.Point}, engine contact {first.Point}, tolerance {tolerance:F4}");
            if (!hill)
                Assert.That(first.Normal.y, Is.EqualTo(1f).Within(1e-4f), "the flat top of the terrain, not an inner edge of its pieces");
        }

        // Ground 0 from x = −20 to 5, a step up to 1.5 from x = 6 on, a pit down to −1 between x = −8 and −6: concave at four
        // corners, so Box2D gets several polygons. The path is given in local points with an offset of (0, −2) on a transform at
        // y = 2 (so the offset is used) and in clockwise order (so the twin must reorder it).
        PolygonCollider2D CreateConcaveTerrain()
        {
            PolygonCollider2D polygon = Create("Terrain", new Vector2(0f, 2f)).AddComponent<PolygonCollider2D>();
            polygon.offset = new Vector2(0f, -2f);
            polygon.points = new[]
            {
                new Vector2(-20f, 0f), new Vector2(-8f, 0f), new Vector2(-8f, -1f), new Vector2(-6f, -1f), new Vector2(-6f, 0f),
                new Vector2(5f, 0f), new Vector2(6f, 1.5f), new Vector2(20f, 1.5f), new Vector2(20f, -3f), new Vector2(-20f, -3f),
            };
            return polygon;
        }

        // A hill rising at 20° from (−2, 0) to its flat top at x = 6: local points half as wide, on a transform scaled 2× in x.
        PolygonCollider2D CreateHill()
        {
            float rise = 8f * Mathf.Tan(20f * Mathf.Deg2Rad);
            PolygonCollider2D polygon = Create("Hill", Vector2.zero).AddComponent<PolygonCollider2D>();
            polygon.transform.localScale = new Vector3(2f, 1f, 1f);
            polygon.points = new[] { new Vector2(-1f, 0f), new Vector2(3f, rise), new Vector2(5f, rise), new Vector2(5f, -2f), new Vector2(-1f, -2f) };
            return polygon;
        }

        static void AddProbe(LandingPredictor predictor, CastShape shape)
        {
            predictor.CastShape = shape;
            switch (shape)
            {
                case CastShape.Ray:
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
    }
}
