using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// Plans against textbook ballistics without damping: the analytic model follows the parabola p0 + v0·t + g·t²/2, so the
    /// planned velocity must equal the closed-form launch; the fixed-step model's step positions lie on the parabola launched
    /// with v0 + g·h/2, so its plans are checked against that recurrence's closed form. The target sits on a short one-sided
    /// ledge facing up, so nothing else is touched.
    /// </summary>
    public class JumpPlannerClosedFormTests
    {
        const double k_G = 9.81;
        static readonly Vector2 k_Gravity = new Vector2(0f, -9.81f);
        static readonly Vector2 k_Launch = new Vector2(1f, 2f);

        static PredictionSettings Analytic()
        {
            var s = PredictionSettings.Default;
            s.Model = MotionModel.Analytic;
            s.RefinementTolerance = 1e-5f;
            return s;
        }

        static PredictionSettings FixedStep()
        {
            var s = PredictionSettings.Default;
            s.ContactOffset = 0f; // the geometric touch, so the closed form needs no skin
            return s;
        }

        /// <summary>A one-sided ledge through the target, facing up, 1 unit either side.</summary>
        static ReferenceCaster Ledge(Vector2 target)
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { target - Vector2.UnitX, target + Vector2.UnitX }, twoSided: false);
            return new ReferenceCaster(world, ProbeShape.Point);
        }

        static JumpPlan Plan(PredictionSettings settings, double d, double h, JumpConstraint constraint)
        {
            Vector2 target = k_Launch + new Vector2((float)d, (float)h);
            var caster = Ledge(target);
            var launch = new LaunchState(k_Launch, Vector2.Zero, k_Gravity);
            JumpPlan plan = JumpPlanner.Plan(launch, target, constraint, settings, ref caster);
            Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Found), $"miss {plan.Miss}, landing {plan.Landing.Status} at {plan.Landing.Point}");
            Assert.That(plan.Miss, Is.LessThanOrEqualTo(JumpPlanner.DefaultTolerance));
            return plan;
        }

        /// <summary>tan θ = (s² ∓ √(s⁴ − g(g·d² + 2·h·s²))) / (g·d): the two launch angles that reach (d, h) at speed s.</summary>
        static Vector2 SpeedFixed(double d, double h, double s, bool high)
        {
            double root = Math.Sqrt(s * s * s * s - k_G * (k_G * d * d + 2 * h * s * s));
            double angle = Math.Atan((s * s + (high ? root : -root)) / (k_G * d));
            return new Vector2((float)(s * Math.Cos(angle)), (float)(s * Math.Sin(angle)));
        }

        static void AssertDescending(Vector2 v, double d)
        {
            double t = d / v.X;
            Assert.That(v.Y - k_G * t, Is.LessThan(0.0), "the test's premise: the closed-form arc comes down onto the ledge");
        }

        static IEnumerable<TestCaseData> SpeedCases()
        {
            foreach (bool high in new[] { false, true })
            {
                string arc = high ? "High" : "Low";
                yield return new TestCaseData(6.0, 0.0, 9.0, high).SetName($"SpeedFixed_{arc}ArcLevelTarget_MatchesClosedForm");
                yield return new TestCaseData(5.0, -2.0, 8.0, high).SetName($"SpeedFixed_{arc}ArcTargetBelow_MatchesClosedForm");
                yield return new TestCaseData(3.0, 1.5, 7.0, high).SetName($"SpeedFixed_{arc}ArcTargetAbove_MatchesClosedForm");
                yield return new TestCaseData(-4.0, 0.5, 8.5, high).SetName($"SpeedFixed_{arc}ArcLeftward_MatchesClosedForm");
            }
        }

        [TestCaseSource(nameof(SpeedCases))]
        public void SpeedFixedAnalytic(double d, double h, double s, bool high)
        {
            // Mirror a leftward target: the closed form is written for d > 0.
            double sign = Math.Sign(d);
            Vector2 truth = SpeedFixed(Math.Abs(d), h, s, high);
            truth.X *= (float)sign;
            AssertDescending(new Vector2(Math.Abs(truth.X), truth.Y), Math.Abs(d));

            JumpPlan plan = Plan(Analytic(), d, h, JumpConstraint.Speed((float)s, high));

            Assert.That(plan.IsHighArc, Is.EqualTo(high));
            Assert.That(plan.Velocity.X, Is.EqualTo(truth.X).Within(1e-3));
            Assert.That(plan.Velocity.Y, Is.EqualTo(truth.Y).Within(1e-3));
        }

        [TestCase(4.0, 0.0, 0.6, TestName = "TimeFixed_Analytic_LevelTarget_MatchesClosedForm")]
        [TestCase(3.0, -1.5, 0.5, TestName = "TimeFixed_Analytic_TargetBelow_MatchesClosedForm")]
        [TestCase(2.0, 1.0, 0.9, TestName = "TimeFixed_Analytic_TargetAbove_MatchesClosedForm")]
        public void TimeFixedAnalytic(double d, double h, double t)
        {
            // p0 + v0·T + g·T²/2 = target  ⇒  v0 = (d − g·T²/2) / T
            double vx = d / t, vy = (h + 0.5 * k_G * t * t) / t;
            AssertDescending(new Vector2((float)vx, (float)vy), d);

            JumpPlan plan = Plan(Analytic(), d, h, JumpConstraint.FlightTime((float)t));

            Assert.That(plan.Velocity.X, Is.EqualTo(vx).Within(1e-3));
            Assert.That(plan.Velocity.Y, Is.EqualTo(vy).Within(1e-3));
            Assert.That(plan.Landing.Time, Is.EqualTo(t).Within(1e-4));
        }

        [TestCase(4.0, 0.0, 2.0, TestName = "ApexFixed_Analytic_LevelTarget_MatchesClosedForm")]
        [TestCase(3.0, -2.0, 1.0, TestName = "ApexFixed_Analytic_TargetBelow_MatchesClosedForm")]
        [TestCase(2.5, 1.0, 1.8, TestName = "ApexFixed_Analytic_TargetAbove_MatchesClosedForm")]
        public void ApexFixedAnalytic(double d, double h, double apex)
        {
            // vy = √(2·g·H); the descending root of h = vy·t − g·t²/2 is t = (vy + √(vy² − 2·g·h)) / g; vx = d / t.
            double vy = Math.Sqrt(2 * k_G * apex);
            double t = (vy + Math.Sqrt(vy * vy - 2 * k_G * h)) / k_G;
            double vx = d / t;

            JumpPlan plan = Plan(Analytic(), d, h, JumpConstraint.ApexHeight((float)apex));

            Assert.That(plan.Velocity.X, Is.EqualTo(vx).Within(1e-3));
            Assert.That(plan.Velocity.Y, Is.EqualTo(vy).Within(1e-3));
        }

        [TestCase(5.0, 0.0, TestName = "MinimumSpeed_Analytic_LevelTarget_MatchesClosedForm")]
        [TestCase(4.0, -3.0, TestName = "MinimumSpeed_Analytic_TargetBelow_MatchesClosedForm")]
        [TestCase(3.0, 2.0, TestName = "MinimumSpeed_Analytic_TargetAbove_MatchesClosedForm")]
        public void MinimumSpeedAnalytic(double d, double h)
        {
            // v² = g·(h + √(d² + h²)), launched at tan θ = v² / (g·d).
            double speedSquared = k_G * (h + Math.Sqrt(d * d + h * h));
            double angle = Math.Atan(speedSquared / (k_G * d));
            double speed = Math.Sqrt(speedSquared);

            JumpPlan plan = Plan(Analytic(), d, h, JumpConstraint.MinimumSpeed());

            // The speed is flat at its minimum, so the angle is known less sharply than the speed.
            Assert.That(plan.Velocity.Length(), Is.EqualTo(speed).Within(1e-4 * speed));
            Assert.That(Math.Atan2(plan.Velocity.Y, plan.Velocity.X), Is.EqualTo(angle).Within(2e-3));
        }

        [TestCase(4.0, 0.0, 30, TestName = "TimeFixed_FixedStep_LevelTarget_MatchesRecurrenceClosedForm")]
        [TestCase(3.0, -1.5, 25, TestName = "TimeFixed_FixedStep_TargetBelow_MatchesRecurrenceClosedForm")]
        [TestCase(2.0, 1.0, 45, TestName = "TimeFixed_FixedStep_TargetAbove_MatchesRecurrenceClosedForm")]
        public void TimeFixedFixedStep(double d, double h, int steps)
        {
            // Step positions: x_n = x0 + t·(v0 + g·h/2) + g·t²/2 at t = n·h. At T = n·h on the target:
            // v0 = (d − g·T²/2) / T − g·h/2.
            double step = PredictionSettings.Default.FixedDeltaTime;
            double t = steps * step;
            double vx = d / t, vy = (h + 0.5 * k_G * t * t) / t + 0.5 * k_G * step;

            JumpPlan plan = Plan(FixedStep(), d, h, JumpConstraint.FlightTime((float)t));

            Assert.That(plan.Velocity.X, Is.EqualTo(vx).Within(1e-3));
            Assert.That(plan.Velocity.Y, Is.EqualTo(vy).Within(1e-3));
            Assert.That(plan.Landing.Step, Is.EqualTo(steps).Within(1));
        }

        [TestCase(6.0, 0.0, 9.0, false, TestName = "SpeedFixed_FixedStep_LowArc_PassesTargetOnRecurrenceClosedForm")]
        [TestCase(6.0, 0.0, 9.0, true, TestName = "SpeedFixed_FixedStep_HighArc_PassesTargetOnRecurrenceClosedForm")]
        [TestCase(4.0, -2.0, 7.0, true, TestName = "SpeedFixed_FixedStep_HighArcBelow_PassesTargetOnRecurrenceClosedForm")]
        public void SpeedFixedFixedStep(double d, double h, double s, bool high)
        {
            JumpPlan plan = Plan(FixedStep(), d, h, JumpConstraint.Speed((float)s, high));
            Vector2 v = plan.Velocity;
            Assert.That(v.Length(), Is.EqualTo(s).Within(1e-4 * s));

            // The step positions lie on the parabola of v0 + g·h/2 (the recurrence's closed form): at the time it crosses
            // the target's x it must be at the target's height, to the chord's sag |g|·h²/8 and the tolerance.
            double step = PredictionSettings.Default.FixedDeltaTime;
            double ux = v.X, uy = v.Y - 0.5 * k_G * step;
            double t = d / ux;
            double y = uy * t - 0.5 * k_G * t * t;
            Assert.That(y, Is.EqualTo(h).Within(JumpPlanner.DefaultTolerance + k_G * step * step / 8));

            // Low and high are the two closed-form angles to within the step's bias g·h/2.
            Vector2 textbook = SpeedFixed(d, h, s, high);
            Assert.That(Vector2.Distance(v, textbook), Is.LessThan(0.5 * k_G * step + 0.05));
        }

        [Test]
        public void MinimumSpeed_FixedStep_IsTheSpeedBelowWhichSpeedFixedFails()
        {
            const double d = 5.0, h = 1.0;
            JumpPlan least = Plan(FixedStep(), d, h, JumpConstraint.MinimumSpeed());
            float speed = least.Velocity.Length();
            double textbook = Math.Sqrt(k_G * (h + Math.Sqrt(d * d + h * h)));
            Assert.That(speed, Is.EqualTo(textbook).Within(0.5 * k_G * PredictionSettings.Default.FixedDeltaTime));

            Vector2 target = k_Launch + new Vector2((float)d, (float)h);
            var caster = Ledge(target);
            var launch = new LaunchState(k_Launch, Vector2.Zero, k_Gravity);
            JumpPlan slower = JumpPlanner.Plan(launch, target, JumpConstraint.Speed(speed * 0.995f), FixedStep(), ref caster);
            JumpPlan faster = JumpPlanner.Plan(launch, target, JumpConstraint.Speed(speed * 1.005f), FixedStep(), ref caster);
            Assert.That(slower.Status, Is.EqualTo(JumpPlanStatus.Unreachable));
            Assert.That(faster.Status, Is.EqualTo(JumpPlanStatus.Found));
        }
    }
}
