using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools.Constraints;
using Is = UnityEngine.TestTools.Constraints.Is;

namespace Touchdown.Tests
{
    /// <summary>
    /// TryPlanJump through a physics scene: the planned velocity, launched in the engine, touches the ledge where planned; a wall
    /// in the way is reported as the blocking collider. Compiled headless; run in Unity.
    /// </summary>
    public sealed class LandingPredictorPlanningTests : PhysicsWorldFixture
    {
        // Stated, not tuned: the planner's default tolerance (1 cm) plus the engine's contact manifold, which may place the
        // contact point up to about the contact offset from the swept probe's (a polygon skin on the ledge).
        const float k_ContactTolerance = 0.02f;

        // The predictor replays Box2D's integration in float: 1 mm over the whole flight.
        const float k_PoseTolerance = 0.001f;

        [Test]
        public void PlannedSpeedJump_LaunchedInEngine_TouchesTheLedgeWherePlanned()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            BoxCollider2D ledge = CreateBox("Ledge", new Vector2(6f, 1.75f), new Vector2(4f, 0.5f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.51f), Vector2.zero);
            CircleCollider2D circle = AddCircle(predictor, 0.5f);
            Sync();
            var target = new Vector2(6.5f, 2f);

            bool found = predictor.TryPlanJump(target, JumpConstraint.Speed(10f), out PlannedJump jump);

            Assert.That(found, Is.True, $"status {jump.Status}, miss {jump.Miss}");
            Assert.That(jump.Collider, Is.SameAs(ledge));
            Assert.That(jump.Velocity.magnitude, Is.EqualTo(10f).Within(1e-3f));
            Rigidbody2D body = predictor.Body;
            Assert.That(jump.ApplyTo(body), Is.True);
            Assert.That(body.GetLinearVelocity(), Is.EqualTo(jump.Velocity), "ApplyTo launches the body on the plan");
            // Discrete collision: the step that registers the contact (IsTouching after it) collides at the pose the step
            // before left, which is the planned landing pose; its contact point is then reported at the poses after the step.
            Vector2 collided = body.position, after = collided;
            int touched = -1;
            for (int call = 1; call <= MaxSimulatedSteps && touched < 0; call++)
            {
                collided = body.position;
                Physics2D.Simulate(Step);
                after = body.position;
                if (circle.IsTouching(ledge))
                    touched = call;
            }
            Assert.That(touched, Is.GreaterThan(0), "the launched body reaches the ledge");
            Assert.That(touched, Is.EqualTo(jump.Landing.Step), "the contact is registered during the planned step");
            Assert.That((collided - jump.Landing.BodyPosition).magnitude, Is.LessThan(k_PoseTolerance),
                $"the pose the registering step collided at, {collided}, is the planned landing pose {jump.Landing.BodyPosition}");
            // The ledge top is flat: the reported point follows the body along it (x), and stays on it (y).
            Vector2 touch = MeanContactPoint(circle) - new Vector2(after.x - collided.x, 0f);
            Assert.That((touch - target).magnitude, Is.LessThan(k_ContactTolerance),
                $"engine contact {touch} (at the colliding pose) in call {touched}, planned {jump.Landing.Point} in step {jump.Landing.Step}, miss {jump.Miss}");
        }

        [Test]
        public void WallInTheWay_ReportsTheWallAsTheBlockingCollider()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            BoxCollider2D wall = CreateBox("Wall", new Vector2(3f, 10f), new Vector2(0.4f, 20f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.51f), Vector2.zero);
            AddCircle(predictor, 0.5f);
            Sync();

            bool found = predictor.TryPlanJump(new Vector2(6f, 0f), JumpConstraint.Speed(9f), out PlannedJump jump);

            Assert.That(found, Is.False);
            Assert.That(jump.Status, Is.EqualTo(JumpPlanStatus.Blocked));
            Assert.That(jump.Collider, Is.SameAs(wall));
            Assert.That(jump.ApplyTo(predictor.Body), Is.False, "a blocked plan launches nothing");
            Assert.That(predictor.Body.GetLinearVelocity(), Is.EqualTo(Vector2.zero));
        }

        [Test]
        public void TryPlanJump_AfterWarmUp_DoesNotAllocate()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.51f), Vector2.zero);
            AddCircle(predictor, 0.5f);
            var arc = new Vector3[256];
            Sync();
            Vector2 launch = predictor.Body.position;
            predictor.TryPlanJump(launch, new Vector2(5f, 0f), JumpConstraint.MinimumSpeed(), out _, arc, out _);

            Assert.That(() => { predictor.TryPlanJump(launch, new Vector2(5f, 0f), JumpConstraint.MinimumSpeed(), out _, arc, out _); }, Is.Not.AllocatingGCMemory());
        }
    }
}
