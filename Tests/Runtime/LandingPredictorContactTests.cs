using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// The headline tests: launch a real Rigidbody2D, predict with the default fixed-step model, then step Physics2D and compare
    /// with when and where Unity first reports the contact. Compiled headless; run in Unity (PlayMode, see the README's testables).
    /// </summary>
    public sealed class LandingPredictorContactTests : PhysicsWorldFixture
    {
        // The prediction's Step is the Simulate call during which Box2D registers the contact, in the body's collision
        // detection mode (how-it-works.md derives it from the collide → solve → TOI order), so IsTouching first turns true
        // after Simulate call Step itself.
        const int k_TouchLag = 0;

        static IEnumerable<TestCaseData> Scenarios()
        {
            foreach (LandingScenario scenario in (LandingScenario[])System.Enum.GetValues(typeof(LandingScenario)))
                yield return new TestCaseData(scenario).SetName($"FixedStepPrediction_{scenario}_MatchesFirstPhysicsContact");
        }

        [TestCaseSource(nameof(Scenarios))]
        public void FixedStepPrediction_Scenario_MatchesFirstPhysicsContact(LandingScenario scenario)
        {
            Build(scenario, out LandingPredictor predictor, out Collider2D bodyCollider, out Collider2D surface);
            Sync();

            bool landed = predictor.TryPredictLanding(out LandingPrediction prediction);
            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(surface), "predicted collider");

            int firstTouch = SimulateUntilTouching(bodyCollider, surface);
            Assert.That(firstTouch, Is.EqualTo(prediction.Step + k_TouchLag),
                $"predicted step {prediction.Step} (t = {prediction.Time:F4} s); IsTouching first true after Simulate call {firstTouch}");

            // After step i the body is at most one step's travel past the exact touch, and Box2D puts the contact point in the
            // middle of the contact offset: |v|·h + offset bounds the distance between the two points.
            float tolerance = prediction.ImpactVelocity.magnitude * Step + Physics2D.defaultContactOffset;
            Vector2 contact = MeanContactPoint(bodyCollider);
            Assert.That((contact - prediction.Point).magnitude, Is.LessThanOrEqualTo(tolerance),
                $"predicted point {prediction.Point}, physics contact {contact}, tolerance {tolerance:F4}");
        }

        [Test]
        public void FixedStepPrediction_DropFromRest_StepMatchesBox2DRecurrence()
        {
            const float radius = 0.5f, height = 3f;
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, height), Vector2.zero);
            AddCircle(predictor, radius);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            // Independent: iterate v ← v + h·g, y ← y + h·v until the circle is within the contact offset of the ground top (y = 0).
            // The body is Discrete (Unity's default): the collide phase of the next step sees that pose and registers it.
            int within = FirstStepAtOrBelow(height, 0.0, Gravity.y, Step, 0.0, radius + Physics2D.defaultContactOffset);
            Assert.That(prediction.Step, Is.EqualTo(within + 1), $"status {prediction.Status}");
            Assert.That(prediction.Time, Is.EqualTo(within * Step).Within(1e-5f), "the instant of the pose the engine registers");
        }

        [Test]
        public void SlopeLanding_EdgeColliderSlope_ReportsSlopeAngleAsGround()
        {
            Build(LandingScenario.JumpOntoEdgeSlope, out LandingPredictor predictor, out _, out _);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            double slope = System.Math.Atan2(3.0, 6.0) * 180.0 / System.Math.PI; // the edge rises 3 over 6
            Assert.That(prediction.SurfaceAngle, Is.EqualTo(slope).Within(0.5), $"status {prediction.Status}");
            Assert.That(prediction.Surface, Is.EqualTo(SurfaceKind.Ground));
        }

        [Test]
        public void WallHit_MidAir_ReportsWallFacingTheBody()
        {
            Build(LandingScenario.WallHitMidAir, out LandingPredictor predictor, out _, out _);
            Sync();

            predictor.TryPredictLanding(out LandingPrediction prediction);

            Assert.That(prediction.Surface, Is.EqualTo(SurfaceKind.Wall), $"status {prediction.Status}");
            Assert.That(prediction.Normal.x, Is.EqualTo(-1f).Within(1e-3f));
        }

        void Build(LandingScenario scenario, out LandingPredictor predictor, out Collider2D bodyCollider, out Collider2D surface)
        {
            switch (scenario)
            {
                case LandingScenario.DropOntoFlatBox:
                    surface = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
                    predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
                    bodyCollider = AddCircle(predictor, 0.5f);
                    return;
                case LandingScenario.JumpOntoEdgeSlope:
                    surface = CreateEdge("Slope", new Vector2(-10f, 0f), new Vector2(2f, 0f), new Vector2(8f, 3f));
                    predictor = CreateBody("Body", new Vector2(1f, 3f), new Vector2(4f, 2f));
                    bodyCollider = AddCircle(predictor, 0.5f);
                    return;
                case LandingScenario.ArcOntoRaisedPlatform:
                    CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
                    surface = CreateBox("Platform", new Vector2(5f, 1.5f), new Vector2(4f, 1f));
                    predictor = CreateBody("Body", new Vector2(0f, 1f), new Vector2(4f, 8f));
                    bodyCollider = AddCircle(predictor, 0.5f);
                    return;
                case LandingScenario.WallHitMidAir:
                    CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
                    surface = CreateBox("Wall", new Vector2(3f, 2f), new Vector2(1f, 6f));
                    predictor = CreateBody("Body", new Vector2(0f, 1f), new Vector2(5f, 3f));
                    bodyCollider = AddCircle(predictor, 0.5f);
                    return;
                case LandingScenario.DampedHeavyArc:
                    surface = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
                    predictor = CreateBody("Body", new Vector2(0f, 4f), new Vector2(2f, 5f), gravityScale: 2.5f, damping: 0.5f);
                    bodyCollider = AddCircle(predictor, 0.5f);
                    return;
                case LandingScenario.CapsuleBodyDrop:
                    surface = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
                    predictor = CreateBody("Body", new Vector2(0f, 3f), new Vector2(1f, 0f));
                    bodyCollider = AddCapsule(predictor, new Vector2(0.6f, 1.8f));
                    return;
                case LandingScenario.CircleCastShapeArc:
                    surface = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
                    predictor = CreateBody("Body", new Vector2(0f, 2f), new Vector2(3f, 4f));
                    bodyCollider = AddCircle(predictor, 0.4f);
                    predictor.CastShape = CastShape.Circle;
                    predictor.ProbeRadius = 0.4f;
                    return;
                case LandingScenario.CapsuleCastShapeArc:
                    surface = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
                    predictor = CreateBody("Body", new Vector2(0f, 2f), new Vector2(3f, 4f));
                    bodyCollider = AddCapsule(predictor, new Vector2(0.6f, 1.8f));
                    predictor.CastShape = CastShape.Capsule;
                    predictor.ProbeSize = new Vector2(0.6f, 1.8f);
                    predictor.CapsuleDirection = CapsuleDirection2D.Vertical;
                    return;
                default: // OneWayPlatformFromAbove
                    surface = CreateOneWayPlatform("Platform", new Vector2(0f, 2.25f), new Vector2(4f, 0.5f));
                    predictor = CreateBody("Body", new Vector2(0f, 5f), new Vector2(0.5f, 0f));
                    bodyCollider = AddCircle(predictor, 0.5f);
                    return;
            }
        }

        /// <summary>First n ≥ 1 with y_n ≤ threshold under Box2D's recurrence, in double precision; −1 if not within 10 000 steps.</summary>
        internal static int FirstStepAtOrBelow(double y, double vy, double gravity, double h, double damping, double threshold)
        {
            for (int n = 1; n <= 10000; n++)
            {
                vy = (vy + h * gravity) / (1.0 + h * damping);
                y += h * vy;
                if (y <= threshold)
                    return n;
            }
            return -1;
        }
    }
}
