using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// Targets the body touches although its centre cannot pass through them: a wall face just beyond the reach of the
    /// centre at the speed asked for, and a launch over the speed cap, which the engine rescales at its first step.
    /// </summary>
    public class JumpPlannerReachTests
    {
        static readonly Vector2 k_Gravity = new Vector2(0f, -9.81f);
        const float k_Radius = 0.3f;

        /// <summary>The textbook smallest launch speed to a point d ahead and h above: v² = g·(h + √(d² + h²)).</summary>
        static double MinimumSpeed(double d, double h) => Math.Sqrt(9.81 * (h + Math.Sqrt(d * d + h * h)));

        [Test]
        public void SpeedFixed_WallFaceBeyondTheCentresReach_IsFound()
        {
            // A wall whose face is x = 5, up to y = 4; the target 2.5 up its face. The circle touches it with its centre at
            // x = 4.7, 2.0 above the launch (4.7 ahead): 8.35 m/s at least. Its centre would need 8.51 m/s to reach the face.
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-20f, 0f), new Vector2(20f, 0f) });
            world.AddBox(new Vector2(5.5f, 2f), new Vector2(1f, 4f), 0f);
            world.BuildIndex();
            var caster = new ReferenceCaster(world, ProbeShape.Circle(k_Radius));
            var settings = PredictionSettings.Default;
            settings.Model = MotionModel.Analytic;
            var launch = new LaunchState(new Vector2(0f, 0.5f), Vector2.Zero, k_Gravity);
            var target = new Vector2(5f, 2.5f);
            double touching = MinimumSpeed(5.0 - k_Radius, 2.0), centred = MinimumSpeed(5.0, 2.0);
            float speed = (float)(0.5 * (touching + centred));
            Assume.That(speed, Is.GreaterThan(touching + 0.05).And.LessThan(centred - 0.05));

            JumpPlan plan = JumpPlanner.Plan(launch, target, JumpConstraint.Speed(speed), settings, ref caster);

            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Found));
            Assert.That(plan.Velocity.Length(), Is.EqualTo(speed).Within(1e-3));
            LandingResult replay = LandingSolver.Predict(new LaunchState(launch.Position, plan.Velocity, k_Gravity), settings, ref caster);
            Assert.That(replay.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(Vector2.Distance(replay.Point, target), Is.LessThanOrEqualTo(JumpPlanner.DefaultTolerance));
            Assert.That(replay.Normal.X, Is.EqualTo(-1f).Within(1e-4), "the wall's face");
        }

        [Test]
        public void TimeFixed_LaunchOverTheCap_IsFoundAsItsUncappedTwin()
        {
            // With a 10 m/s cap, a launch at (7, 8) (10.6 m/s) is rescaled at its first step: it flies the path of the launch
            // v₀′ = v₁ − h·g whose first step lands on that same v₁ uncapped, itself faster than the cap.
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-20f, 0f), new Vector2(30f, 0f) });
            world.BuildIndex();
            var caster = new ReferenceCaster(world, ProbeShape.Circle(k_Radius));
            var settings = PredictionSettings.Default;
            settings.MaxTranslationSpeed = 10f;
            var truth = new Vector2(7f, 8f);
            var start = new Vector2(0f, 0.5f);
            LandingResult forward = LandingSolver.Predict(new LaunchState(start, truth, k_Gravity), settings, ref caster);
            Assume.That(forward.Status, Is.EqualTo(LandingStatus.Landed));

            var launch = new LaunchState(start, Vector2.Zero, k_Gravity);
            JumpPlan plan = JumpPlanner.Plan(launch, forward.Point, JumpConstraint.FlightTime(forward.Time), settings, ref caster);

            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Found));
            float h = settings.FixedDeltaTime;
            Vector2 first = plan.Velocity + h * k_Gravity; // Box2D's first velocity update, no damping
            Assert.That(first.Length(), Is.LessThanOrEqualTo(10f + 1e-3f), "the plan's own first step is not capped");
            Assert.That(plan.Velocity.Length(), Is.GreaterThan(10f), "a path no launch within the cap flies");
            Vector2 truthFirst = (truth + h * k_Gravity) * (10f / (truth + h * k_Gravity).Length());
            Assert.That(Vector2.Distance(first, truthFirst), Is.LessThanOrEqualTo(1e-3f), "the same first velocity as the capped launch");
            LandingResult replay = LandingSolver.Predict(new LaunchState(start, plan.Velocity, k_Gravity), settings, ref caster);
            Assert.That(Vector2.Distance(replay.Point, forward.Point), Is.LessThanOrEqualTo(JumpPlanner.DefaultTolerance));
            Assert.That(replay.Time, Is.EqualTo(forward.Time).Within(h));
        }
    }
}
