using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>Blocked, unreachable and invalid plans, the other-arc fallback, bounded work and zero allocation.</summary>
    public class JumpPlannerStatusTests
    {
        static readonly Vector2 k_Gravity = new Vector2(0f, -9.81f);
        static readonly Vector2 k_Launch = new Vector2(0f, 0.5f);
        static readonly Vector2 k_Target = new Vector2(6f, 0f);

        static LaunchState Launch => new LaunchState(k_Launch, Vector2.Zero, k_Gravity);

        /// <summary>Ground along y = 0 and, when <paramref name="wallHeight"/> &gt; 0, a thin wall at x = 3 up to that height.</summary>
        static ReferenceCaster GroundWithWall(float wallHeight, out int wallId)
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-50f, 0f), new Vector2(50f, 0f) });
            wallId = wallHeight > 0f ? world.AddBox(new Vector2(3f, 0.5f * wallHeight), new Vector2(0.2f, wallHeight), 0f) : 0;
            return new ReferenceCaster(world, ProbeShape.Circle(0.25f));
        }

        static JumpPlan Plan(ref ReferenceCaster caster, JumpConstraint constraint, Vector2? target = null, PredictionSettings? settings = null) =>
            JumpPlanner.Plan(Launch, target ?? k_Target, constraint, settings ?? PredictionSettings.Default, ref caster);

        [Test]
        public void Blocked_WallTallerThanBothArcs_ReportsTheWallHit()
        {
            var caster = GroundWithWall(40f, out int wall);
            JumpPlan plan = Plan(ref caster, JumpConstraint.Speed(9f));

            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Blocked));
            Assert.That(plan.Landing.SurfaceId, Is.EqualTo(wall));
            Assert.That(plan.Landing.Normal.X, Is.EqualTo(-1f).Within(1e-4), "the wall's face toward the launch");
            Assert.That(plan.Landing.Point.X, Is.EqualTo(2.9f).Within(1e-3));
            Assert.That(plan.IsHighArc, Is.False, "the arc asked for is the one reported");
            Assert.That(plan.Miss, Is.GreaterThan(JumpPlanner.DefaultTolerance));
        }

        [Test]
        public void Blocked_LowArcHitsWall_HighArcIsFound()
        {
            // At 9 m/s the closed-form low arc to (6, 0.25) crosses x = 3 about 1 m up, the high arc about 4 m up:
            // a 2.5 m wall stops only the low one.
            var caster = GroundWithWall(2.5f, out _);
            JumpPlan plan = Plan(ref caster, JumpConstraint.Speed(9f));

            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Found));
            Assert.That(plan.IsHighArc, Is.True);
            Assert.That(plan.Velocity.Length(), Is.EqualTo(9f).Within(1e-3));
            Assert.That(Vector2.Distance(plan.Landing.Point, k_Target), Is.LessThanOrEqualTo(JumpPlanner.DefaultTolerance));
        }

        [Test]
        public void Blocked_TimeFixedIntoWall_HasNoOtherArc()
        {
            var caster = GroundWithWall(40f, out int wall);
            JumpPlan plan = Plan(ref caster, JumpConstraint.FlightTime(1f));
            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Blocked));
            Assert.That(plan.Landing.SurfaceId, Is.EqualTo(wall));
        }

        static IEnumerable<TestCaseData> UnreachableCases()
        {
            // v_min² = g·(h + √(d² + h²)) with d = 6, h = −0.5 (the probe centre starts 0.5 above the ground): about 7.4 m/s.
            yield return new TestCaseData(JumpConstraint.Speed(5f), k_Target).SetName("Unreachable_SpeedBelowMinimum");
            yield return new TestCaseData(JumpConstraint.FlightTime(20f), k_Target).SetName("Unreachable_FlightTimeBeyondWindow");
            yield return new TestCaseData(JumpConstraint.ApexHeight(1f), new Vector2(6f, 3f)).SetName("Unreachable_ApexBelowTarget");
            yield return new TestCaseData(JumpConstraint.MinimumSpeed(), new Vector2(6f, 2f)).SetName("Unreachable_TargetInMidAir");
            yield return new TestCaseData(JumpConstraint.Speed(150f), k_Target).SetName("Unreachable_SpeedAboveCap");
        }

        [TestCaseSource(nameof(UnreachableCases))]
        public void Unreachable(JumpConstraint constraint, Vector2 target)
        {
            var caster = GroundWithWall(0f, out _);
            JumpPlan plan = Plan(ref caster, constraint, target);
            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Unreachable));
        }

        [Test]
        public void Unreachable_ApexWithoutGravity_IsUnreachable()
        {
            var caster = GroundWithWall(0f, out _);
            var launch = new LaunchState(k_Launch, Vector2.Zero, Vector2.Zero);
            JumpPlan plan = JumpPlanner.Plan(launch, k_Target, JumpConstraint.ApexHeight(2f), PredictionSettings.Default, ref caster);
            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Unreachable));
        }

        [Test]
        public void ZeroGravity_SpeedFixed_FliesStraightAtThatSpeed()
        {
            var caster = GroundWithWall(0f, out _);
            var launch = new LaunchState(k_Launch, Vector2.Zero, Vector2.Zero);
            JumpPlan plan = JumpPlanner.Plan(launch, k_Target, JumpConstraint.Speed(4f), PredictionSettings.Default, ref caster);
            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Found));
            // A straight line: the direction from the launch to where the circle's centre touches.
            Vector2 direction = Vector2.Normalize(plan.Landing.CenterOfMass - k_Launch);
            Assert.That(Vector2.Dot(Vector2.Normalize(plan.Velocity), direction), Is.EqualTo(1f).Within(1e-5));
            Assert.That(plan.Velocity.Length(), Is.EqualTo(4f).Within(1e-3));
        }

        [TestCase(MotionModel.Paper, TestName = "PaperModel_SpeedFixed_LandsWithinTolerance")]
        [TestCase(MotionModel.Analytic, TestName = "AnalyticModel_SpeedFixed_LandsWithinTolerance")]
        public void OtherModels_SpeedFixed_LandWithinTolerance(MotionModel model)
        {
            var caster = GroundWithWall(0f, out _);
            var settings = PredictionSettings.Default;
            settings.Model = model;
            settings.TimeStep = 0.05f; // the paper's chords sag up to |g|·Δt²/8 = 3 mm below the curve: the aim corrections absorb it
            JumpPlan plan = Plan(ref caster, JumpConstraint.Speed(9f, true), settings: settings);
            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Found));
            LandingResult replay = LandingSolver.Predict(new LaunchState(k_Launch, plan.Velocity, k_Gravity), settings, ref caster);
            Assert.That(Vector2.Distance(replay.Point, k_Target), Is.LessThanOrEqualTo(JumpPlanner.DefaultTolerance));
            Assert.That(plan.Velocity.Length(), Is.EqualTo(9f).Within(1e-3));
        }

        static IEnumerable<TestCaseData> InvalidCases()
        {
            var nan = new Vector2(float.NaN, 0f);
            var bad = PredictionSettings.Default;
            bad.FixedDeltaTime = 0f;
            yield return new TestCaseData(new LaunchState(nan, Vector2.Zero, k_Gravity), k_Target, JumpConstraint.MinimumSpeed(), PredictionSettings.Default, 0.01f, JumpPlanStatus.InvalidLaunch).SetName("Invalid_NaNLaunch_InvalidLaunch");
            yield return new TestCaseData(Launch, nan, JumpConstraint.MinimumSpeed(), PredictionSettings.Default, 0.01f, JumpPlanStatus.InvalidLaunch).SetName("Invalid_NaNTarget_InvalidLaunch");
            yield return new TestCaseData(Launch, new Vector2(1e8f, 0f), JumpConstraint.MinimumSpeed(), PredictionSettings.Default, 0.01f, JumpPlanStatus.InvalidLaunch).SetName("Invalid_FarTarget_InvalidLaunch");
            yield return new TestCaseData(new LaunchState(k_Launch, Vector2.Zero, new Vector2(0f, float.PositiveInfinity)), k_Target, JumpConstraint.MinimumSpeed(), PredictionSettings.Default, 0.01f, JumpPlanStatus.InvalidLaunch).SetName("Invalid_InfiniteGravity_InvalidLaunch");
            yield return new TestCaseData(Launch, k_Target, JumpConstraint.MinimumSpeed(), bad, 0.01f, JumpPlanStatus.InvalidSettings).SetName("Invalid_BadSettings_InvalidSettings");
            yield return new TestCaseData(Launch, k_Target, JumpConstraint.Speed(float.NaN), PredictionSettings.Default, 0.01f, JumpPlanStatus.InvalidSettings).SetName("Invalid_NaNSpeed_InvalidSettings");
            yield return new TestCaseData(Launch, k_Target, JumpConstraint.FlightTime(-1f), PredictionSettings.Default, 0.01f, JumpPlanStatus.InvalidSettings).SetName("Invalid_NegativeTime_InvalidSettings");
            yield return new TestCaseData(Launch, k_Target, JumpConstraint.ApexHeight(0f), PredictionSettings.Default, 0.01f, JumpPlanStatus.InvalidSettings).SetName("Invalid_ZeroApex_InvalidSettings");
            yield return new TestCaseData(Launch, k_Target, JumpConstraint.MinimumSpeed(), PredictionSettings.Default, 0f, JumpPlanStatus.InvalidSettings).SetName("Invalid_ZeroTolerance_InvalidSettings");
            yield return new TestCaseData(Launch, k_Target, JumpConstraint.MinimumSpeed(), PredictionSettings.Default, float.NaN, JumpPlanStatus.InvalidSettings).SetName("Invalid_NaNTolerance_InvalidSettings");
        }

        [TestCaseSource(nameof(InvalidCases))]
        public void Invalid(LaunchState launch, Vector2 target, JumpConstraint constraint, PredictionSettings settings, float tolerance, JumpPlanStatus expected)
        {
            var caster = GroundWithWall(0f, out _);
            JumpPlan plan = JumpPlanner.Plan(launch, target, constraint, settings, ref caster, tolerance);
            Assert.That(plan.Status, Is.EqualTo(expected));
            Assert.That(plan.Casts, Is.Zero);
            Assert.That(plan.Iterations, Is.Zero);
        }

        [Test]
        public void Invalid_CasterWithoutWorld_UnsupportedProbe()
        {
            var caster = default(ReferenceCaster);
            JumpPlan plan = Plan(ref caster, JumpConstraint.MinimumSpeed());
            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.UnsupportedProbe));
            Assert.That(plan.Casts, Is.Zero);
        }

        [Test]
        public void LaunchVelocity_IsIgnored()
        {
            var caster = GroundWithWall(0f, out _);
            var moving = new LaunchState(k_Launch, new Vector2(float.NaN, 3f), k_Gravity);
            JumpPlan a = JumpPlanner.Plan(moving, k_Target, JumpConstraint.MinimumSpeed(), PredictionSettings.Default, ref caster);
            JumpPlan b = Plan(ref caster, JumpConstraint.MinimumSpeed());
            Assert.That(a.Status, Is.EqualTo(JumpPlanStatus.Found));
            Assert.That(a.Velocity, Is.EqualTo(b.Velocity));
        }

        [Test]
        public void Extremes_NeverThrow_AndStayWithinBudget()
        {
            var caster = GroundWithWall(4f, out _);
            var launches = new[]
            {
                new LaunchState(new Vector2(9e6f, 9e6f), Vector2.Zero, k_Gravity),
                new LaunchState(k_Launch, Vector2.Zero, new Vector2(0f, -9e5f)),
                new LaunchState(k_Launch, Vector2.Zero, k_Gravity, -1f),
                new LaunchState(k_Launch, Vector2.Zero, k_Gravity, 1f, 9e5f),
                new LaunchState(k_Target, Vector2.Zero, k_Gravity),
            };
            var constraints = new[] { JumpConstraint.MinimumSpeed(), JumpConstraint.Speed(1e-3f), JumpConstraint.Speed(1e6f, true), JumpConstraint.FlightTime(1e-6f), JumpConstraint.ApexHeight(1e6f) };
            var settings = PredictionSettings.Default;
            settings.RiseGravityMultiplier = 0f;
            settings.TerminalSpeed = 1f;
            foreach (LaunchState launch in launches)
            {
                foreach (JumpConstraint constraint in constraints)
                {
                    foreach (PredictionSettings s in new[] { PredictionSettings.Default, settings })
                    {
                        JumpPlan plan = JumpPlanner.Plan(launch, k_Target, constraint, s, ref caster);
                        Assert.That(plan.Status, Is.Not.EqualTo(JumpPlanStatus.None));
                        Assert.That(plan.Iterations, Is.LessThanOrEqualTo(JumpPlanner.MaxIterations));
                        Assert.That(plan.Casts, Is.LessThanOrEqualTo(2 * JumpPlanner.MaxPredictionsPerArc * PredictionLimits.MaxCasts(s.EffectiveSteps)));
                        if (plan.IsFound)
                            Assert.That(plan.Miss, Is.LessThanOrEqualTo(JumpPlanner.DefaultTolerance));
                    }
                }
            }
        }

        [Test]
        public void Plan_AfterWarmUp_AllocatesNothing()
        {
            var caster = new ReferenceCaster(PlanningLevel.World, ProbeShape.Capsule(new Vector2(0.5f, 1.2f)));
            var launch = new LaunchState(new Vector2(-10.5f, 2f), Vector2.Zero, PlanningLevel.Gravity, 1f, 0.3f);
            var settings = PredictionSettings.Default;
            settings.FallGravityMultiplier = 1.6f;
            var target = new Vector2(-16f, 0f);
            JumpPlanner.Plan(launch, target, JumpConstraint.MinimumSpeed(), settings, ref caster); // warm-up (JIT, statics)

            long before = GC.GetAllocatedBytesForCurrentThread();
            int found = 0;
            for (int i = 0; i < 20; i++)
            {
                JumpConstraint constraint = (i % 4) switch
                {
                    0 => JumpConstraint.MinimumSpeed(),
                    1 => JumpConstraint.Speed(10f, (i & 1) == 1),
                    2 => JumpConstraint.FlightTime(0.9f),
                    _ => JumpConstraint.ApexHeight(4f),
                };
                found += JumpPlanner.Plan(launch, target + new Vector2(0.05f * i, 0f), constraint, settings, ref caster).IsFound ? 1 : 0;
            }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

            Assert.That(found, Is.GreaterThan(0), "the loop must exercise found plans");
            Assert.That(allocated, Is.EqualTo(0L));
        }
    }
}
