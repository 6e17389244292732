using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// TryPlanJump with a moving platform (<see cref="PlatformMotion"/>) crossing the arc: the plan is checked against the platform
    /// where it will be, with either probe (the body's colliders or a primitive), and the planned velocity, launched in the
    /// engine with the platform moving, touches the ground where planned. Compiled headless; run in Unity.
    /// </summary>
    public sealed class LandingPredictorMovingPlanTests : PhysicsWorldFixture
    {
        // The scene: a body of radius 0.5 resting on the ground (top at y = 0) jumps at 10 m/s to (6, 0). The two arcs of that
        // speed leave at θ = ½·asin(g·6/10²) ≈ 18.0° and 72.0° (the centre's offset from the contact point is vertical on the flat
        // ground, so the centre flies 6 m level). The low arc reaches its apex, x ≈ 3, y ≈ 0.51 + (10·sin 18°)²/(2g) ≈ 1.0, at
        // t ≈ 0.31 s; the high arc passes x = 3 at t ≈ 0.97 s, 4 m higher.
        const float k_Speed = 10f;
        const float k_Radius = 0.5f;
        static readonly Vector2 k_Target = new Vector2(6f, 0f);

        // A kinematic platform sliding right at 40 m/s at the high apex's height, y ≈ 0.51 + (10·sin 72°)²/(2g) ≈ 5.1, so it is at
        // x = 3 at t = 0.97 s: it cuts the high arc. It is at x = −35.8 now, where no arc passes, and never comes below 5 m, which
        // the low arc (centre at most 1.0 high, its top 1.5) never reaches.
        const float k_PlatformSpeed = 40f;
        const float k_PlatformStartX = 3f - k_PlatformSpeed * 0.97f;
        const float k_PlatformY = 5.1f;

        // The planner's default tolerance (world units): a found plan's contact point lies within it of the target.
        const float k_PlanTolerance = 0.01f;

        static IEnumerable<TestCaseData> Probes()
        {
            yield return new TestCaseData(CastShape.AttachedColliders).SetName("TryPlanJump_PlatformCrossingTheHighArc_AttachedColliders_PlanAgreesWithThePlatform");
            yield return new TestCaseData(CastShape.Circle).SetName("TryPlanJump_PlatformCrossingTheHighArc_Circle_PlanAgreesWithThePlatform");
        }

        [TestCaseSource(nameof(Probes))]
        public void TryPlanJump_PlatformCrossingTheHighArc_PlanAgreesWithThePlatform(CastShape probe)
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            BoxCollider2D platform = CreateBox("Platform", new Vector2(k_PlatformStartX, k_PlatformY), new Vector2(1f, 0.2f));
            Rigidbody2D slider = platform.gameObject.AddComponent<Rigidbody2D>();
            slider.bodyType = RigidbodyType2D.Kinematic;
            slider.SetLinearVelocity(new Vector2(k_PlatformSpeed, 0f));
            platform.gameObject.AddComponent<PlatformMotion>();
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, k_Radius + 0.01f), Vector2.zero);
            CircleCollider2D circle = AddCircle(predictor, k_Radius);
            predictor.CastShape = probe;
            predictor.ProbeRadius = k_Radius;
            Sync();

            bool found = predictor.TryPlanJump(k_Target, JumpConstraint.Speed(k_Speed), out PlannedJump jump);

            // The plan and its replay (which draws the arc and names the collider) describe the same touch.
            Assert.That(jump.Landing.Step, Is.EqualTo(jump.Plan.Landing.Step), $"status {jump.Status}, collider {jump.Collider}");
            Assert.That((jump.Landing.Point - new Vector2(jump.Plan.Landing.Point.X, jump.Plan.Landing.Point.Y)).magnitude, Is.LessThan(1e-4f));
            Assert.That(found && jump.IsHighArc, Is.False, "the high arc meets the platform where it will be");
            if (!found)
            {
                // Blocked, and the blocking touch (which the replay agrees with, above) is reported with its collider.
                Assert.That(jump.Status, Is.EqualTo(JumpPlanStatus.Blocked));
                Assert.That(jump.Collider, Is.SameAs(jump.IsHighArc ? platform : ground), $"high arc {jump.IsHighArc}");
                return;
            }
            Assert.That(jump.Collider, Is.SameAs(ground), "the landing the plan reports is on the ground");
            Assert.That((jump.Landing.Point - k_Target).magnitude, Is.LessThanOrEqualTo(k_PlanTolerance));

            // The engine, with the platform really moving: the body never meets it and, once it has left the ground, first
            // touches the ground again in the planned step.
            Assert.That(jump.ApplyTo(predictor.Body), Is.True);
            int touched = -1;
            bool left = false;
            for (int call = 1; call <= MaxSimulatedSteps && touched < 0; call++)
            {
                Physics2D.Simulate(Step);
                Assert.That(circle.IsTouching(platform), Is.False, $"the body meets the platform in Simulate call {call}");
                bool touching = circle.IsTouching(ground);
                if (left && touching)
                    touched = call;
                left |= !touching;
            }
            Assert.That(touched, Is.EqualTo(jump.Landing.Step), "the contact is registered during the planned step");
        }
    }
}
