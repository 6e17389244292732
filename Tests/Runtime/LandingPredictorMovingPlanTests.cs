using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// TryPlanJump with a moving platform (<see cref="PlatformMotion"/> on a kinematic body) crossing an arc, with either probe
    /// (the body's colliders or a primitive): the plan is checked against the platform where it will be, so the plan and its
    /// replay (<see cref="PlannedJump.Landing"/>, <see cref="PlannedJump.Collider"/>) describe the same touch, and a planned
    /// velocity launched in the engine with the platform moving never meets it. Compiled headless; run in Unity.
    /// </summary>
    public sealed class LandingPredictorMovingPlanTests : PhysicsWorldFixture
    {
        // Every scene: a body of radius 0.5 resting on the ground (top at y = 0) jumps at 10 m/s; a 1 × 0.2 platform slides right
        // at 40 m/s at a height and time where it cuts one of the two arcs of that speed and clears the other.
        const float k_Speed = 10f;
        const float k_Radius = 0.5f;
        const float k_PlatformSpeed = 40f;

        // The planner's default tolerance (world units): a found plan's contact point lies within it of the target.
        const float k_PlanTolerance = 0.01f;

        static IEnumerable<TestCaseData> Probes(string name)
        {
            yield return new TestCaseData(CastShape.AttachedColliders).SetName(name.Replace("Probe", "AttachedColliders"));
            yield return new TestCaseData(CastShape.Circle).SetName(name.Replace("Probe", "Circle"));
        }

        static IEnumerable<TestCaseData> HighArcCases() => Probes("TryPlanJump_Probe_PlatformCrossingTheHighArc_PlanAndReplayAgree");

        static IEnumerable<TestCaseData> LowArcCases() => Probes("TryPlanJump_Probe_PlatformCrossingTheLowArc_HighArcMissesItInTheEngine");

        // To (6, 0) on the ground: the arcs leave at θ = ½·asin(g·6/10²) ≈ 18.0° and 72.0° (the centre flies 6 m level). The high
        // arc's apex, x ≈ 3, y ≈ 0.51 + (10·sin 72°)²/(2g) ≈ 5.1, comes at t ≈ 0.97 s; the platform is there then (it is at
        // x = −35.8 now, where no arc passes) and never below 5 m, which the low arc (centre at most 1.0 high) never reaches.
        [TestCaseSource(nameof(HighArcCases))]
        public void TryPlanJump_PlatformCrossingTheHighArc_PlanAndReplayAgree(CastShape probe)
        {
            var target = new Vector2(6f, 0f);
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            BoxCollider2D platform = CreatePlatform(new Vector2(3f - k_PlatformSpeed * 0.97f, 5.1f));
            LandingPredictor predictor = CreateJumper(probe, out _);

            bool found = predictor.TryPlanJump(target, JumpConstraint.Speed(k_Speed), out PlannedJump jump);

            AssertReplayAgrees(jump);
            Assert.That(found && jump.IsHighArc, Is.False, "the high arc meets the platform where it will be");
            if (found)
            {
                Assert.That(jump.Collider, Is.SameAs(ground), "a found plan lands on the ground");
                Assert.That((jump.Landing.Point - target).magnitude, Is.LessThanOrEqualTo(k_PlanTolerance));
            }
            else
            {
                // Blocked, and the blocking touch (which the replay agrees with) is reported with its collider.
                Assert.That(jump.Status, Is.EqualTo(JumpPlanStatus.Blocked));
                Assert.That(jump.Collider, Is.SameAs(jump.IsHighArc ? platform : ground), $"high arc {jump.IsHighArc}");
            }
        }

        // To (6.5, 2) on a ledge (x in [4, 8], top at y = 2): the low arc leaves at about (8.2, 5.8) m/s, the high one at about
        // (4.1, 9.1) m/s. At t = 0.45 s the low arc's centre is at (3.68, 2.10), where the platform is then (it is at x = −14.3
        // now); it passes under the high arc's centre at t ≈ 0.40 s, when that centre is at y ≈ 3.37 (the body's bottom 0.66
        // above the platform's top), and is gone long before the high arc comes down.
        [TestCaseSource(nameof(LowArcCases))]
        public void TryPlanJump_PlatformCrossingTheLowArc_HighArcMissesItInTheEngine(CastShape probe)
        {
            var target = new Vector2(6.5f, 2f);
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            BoxCollider2D ledge = CreateBox("Ledge", new Vector2(6f, 1.75f), new Vector2(4f, 0.5f));
            BoxCollider2D platform = CreatePlatform(new Vector2(3.68f - k_PlatformSpeed * 0.45f, 2.1f));
            LandingPredictor predictor = CreateJumper(probe, out CircleCollider2D circle);

            bool found = predictor.TryPlanJump(target, JumpConstraint.Speed(k_Speed), out PlannedJump jump);

            AssertReplayAgrees(jump);
            Assert.That(found, Is.True, $"status {jump.Status}, high arc {jump.IsHighArc}, collider {jump.Collider}");
            Assert.That(jump.IsHighArc, Is.True, "the low arc meets the platform where it will be");
            Assert.That(jump.Collider, Is.SameAs(ledge));
            Assert.That((jump.Landing.Point - target).magnitude, Is.LessThanOrEqualTo(k_PlanTolerance));

            // The engine, with the platform really moving: the body never meets it and first touches the ledge in the planned step.
            Assert.That(jump.ApplyTo(predictor.Body), Is.True);
            int touched = -1;
            for (int call = 1; call <= MaxSimulatedSteps && touched < 0; call++)
            {
                Physics2D.Simulate(Step);
                Assert.That(circle.IsTouching(platform), Is.False, $"the body meets the platform in Simulate call {call}");
                if (circle.IsTouching(ledge))
                    touched = call;
            }
            Assert.That(touched, Is.EqualTo(jump.Landing.Step), "the contact is registered during the planned step");
        }

        // The plan's own landing and the replay that draws the arc and names the collider are the same touch.
        static void AssertReplayAgrees(in PlannedJump jump)
        {
            Assert.That(jump.Landing.Step, Is.EqualTo(jump.Plan.Landing.Step), $"status {jump.Status}, collider {jump.Collider}");
            var planned = new Vector2(jump.Plan.Landing.Point.X, jump.Plan.Landing.Point.Y);
            Assert.That((jump.Landing.Point - planned).magnitude, Is.LessThan(1e-4f), $"replay {jump.Landing.Point}, plan {planned}");
        }

        BoxCollider2D CreatePlatform(Vector2 start)
        {
            BoxCollider2D platform = CreateBox("Platform", start, new Vector2(1f, 0.2f));
            Rigidbody2D slider = platform.gameObject.AddComponent<Rigidbody2D>();
            slider.bodyType = RigidbodyType2D.Kinematic;
            slider.SetLinearVelocity(new Vector2(k_PlatformSpeed, 0f));
            platform.gameObject.AddComponent<PlatformMotion>();
            return platform;
        }

        LandingPredictor CreateJumper(CastShape probe, out CircleCollider2D circle)
        {
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, k_Radius + 0.01f), Vector2.zero);
            circle = AddCircle(predictor, k_Radius);
            predictor.CastShape = probe;
            predictor.ProbeRadius = k_Radius;
            Sync();
            return predictor;
        }
    }
}
