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
    /// point on its contact (the segment between its manifold points), within one step's travel plus the contact offset.
    /// </summary>
    public sealed class PolygonGroundTests : PhysicsWorldFixture
    {
        // The first OnCollisionEnter2D with every contact point: a face landed on flat is touched along a segment, and the
        // predicted point may be anywhere on it.
        sealed class FirstContact : MonoBehaviour
        {
            public int CurrentStep;
            public int Step;
            public Collider2D Other;
            public Vector2 Normal;
            public readonly List<Vector2> Points = new List<Vector2>();

            void OnCollisionEnter2D(Collision2D collision)
            {
                if (Other != null)
                    return;
                Step = CurrentStep;
                Other = collision.collider;
                Normal = collision.contactCount > 0 ? collision.GetContact(0).normal : Vector2.zero;
                for (int i = 0; i < collision.contactCount; i++)
                    Points.Add(collision.GetContact(i).point);
            }
        }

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
            FirstContact recorder = predictor.gameObject.AddComponent<FirstContact>();
            Sync();

            bool landed = predictor.TryPredictLanding(out LandingPrediction prediction);
            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(ground), "predicted collider");

            for (int call = 1; call <= MaxSimulatedSteps && recorder.Other == null; call++)
            {
                recorder.CurrentStep = call;
                Physics2D.Simulate(Step);
            }
            Assert.That(recorder.Other, Is.Not.Null, "the engine sent no OnCollisionEnter2D");
            Assert.That(recorder.Other, Is.SameAs(ground), $"first contact with {recorder.Other.name}");
            Assert.That(recorder.Step, Is.EqualTo(prediction.Step),
                $"predicted step {prediction.Step} (t = {prediction.Time:F4} s); OnCollisionEnter2D during Simulate call {recorder.Step}");
            float tolerance = prediction.ImpactVelocity.magnitude * Step + Physics2D.defaultContactOffset;
            float distance = DistanceToContact(prediction.Point, recorder.Points);
            Assert.That(distance, Is.LessThanOrEqualTo(tolerance),
                $"predicted point {prediction.Point}, engine contact points {string.Join(" ", recorder.Points)}, tolerance {tolerance:F4}");
            if (!hill)
                Assert.That(recorder.Normal.y, Is.EqualTo(1f).Within(1e-4f), "the flat top of the terrain, not an inner edge of its pieces");
        }

        // Distance from p to the segment between the first and last contact point (a single point when there is one).
        static float DistanceToContact(Vector2 p, List<Vector2> points)
        {
            if (points.Count == 0)
                return float.PositiveInfinity;
            Vector2 a = points[0], ab = points[points.Count - 1] - a;
            float t = ab.sqrMagnitude > 0f ? System.Math.Clamp(Vector2.Dot(p - a, ab) / ab.sqrMagnitude, 0f, 1f) : 0f;
            return (p - (a + ab * t)).magnitude;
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
            float rise = (float)(8.0 * System.Math.Tan(20.0 * System.Math.PI / 180.0));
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
