using System;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Samples.LandingLegs.Tests
{
    public class CriticalSpring2DTests
    {
        // ω·h from the half-life definition (1 + x)·e^(−x) = 1/2, found here by bisection, independently of the code under test.
        static readonly double s_OmegaTimesHalfLife = SolveHalfLifeConstant();

        [Test]
        public void Step_ManyFrames_MatchesClosedFormCriticallyDampedSolution()
        {
            const float halfLife = 0.2f, dt = 1f / 60f;
            var x0 = new Vector2(1f, -2f);
            var v0 = new Vector2(3f, 0.5f);
            var target = new Vector2(4f, 1f);
            var spring = new CriticalSpring2D(x0, halfLife) { Velocity = v0 };
            double omega = s_OmegaTimesHalfLife / halfLife;

            for (int i = 1; i <= 120; i++)
            {
                spring.Step(target, dt);
                double t = i * (double)dt;
                Assert.That(spring.Position.X, Is.EqualTo(ClosedForm(x0.X, v0.X, target.X, omega, t)).Within(1e-4), $"x at frame {i}");
                Assert.That(spring.Position.Y, Is.EqualTo(ClosedForm(x0.Y, v0.Y, target.Y, omega, t)).Within(1e-4), $"y at frame {i}");
            }
        }

        [Test]
        public void Step_OneHalfLifeFromRest_HalvesTheDistance()
        {
            var spring = new CriticalSpring2D(new Vector2(2f, 0f), 0.3f);
            spring.Step(new Vector2(0f, 2f), 0.3f);

            Vector2 remaining = spring.Position - new Vector2(0f, 2f);
            Assert.That(remaining.X, Is.EqualTo(1f).Within(1e-5f));
            Assert.That(remaining.Y, Is.EqualTo(-1f).Within(1e-5f));
        }

        [Test]
        public void Step_SplitIntoManyFrames_SameAsOneLargeStep()
        {
            var start = new CriticalSpring2D(new Vector2(-1f, 3f), 0.15f) { Velocity = new Vector2(-4f, 2f) };
            var target = new Vector2(0.5f, 0.5f);
            CriticalSpring2D single = start, split = start;
            single.Step(target, 0.5f);
            for (int i = 0; i < 50; i++)
                split.Step(target, 0.01f);

            Assert.That(split.Position.X, Is.EqualTo(single.Position.X).Within(1e-5f));
            Assert.That(split.Position.Y, Is.EqualTo(single.Position.Y).Within(1e-5f));
            Assert.That(split.Velocity.X, Is.EqualTo(single.Velocity.X).Within(1e-4f));
            Assert.That(split.Velocity.Y, Is.EqualTo(single.Velocity.Y).Within(1e-4f));
        }

        [Test]
        public void Step_FromRestWithUnevenFrames_ApproachesMonotonicallyWithoutOvershoot()
        {
            var x0 = new Vector2(0f, 0f);
            var target = new Vector2(1f, -2f);
            var spring = new CriticalSpring2D(x0, 0.1f);
            float previous = Vector2.Distance(x0, target);
            for (int i = 0; i < 400; i++)
            {
                spring.Step(target, i % 3 == 0 ? 0.05f : 0.004f);
                float distance = Vector2.Distance(spring.Position, target);
                Assert.That(distance, Is.LessThanOrEqualTo(previous), $"frame {i}");
                Assert.That(Vector2.Dot(spring.Position - target, x0 - target), Is.GreaterThanOrEqualTo(0f), $"overshoot at frame {i}");
                previous = distance;
            }
        }

        [TestCaseSource(nameof(s_HalfLifeCounts))]
        public void Step_AfterKHalfLives_WithinClosedFormBound(int k)
        {
            const float halfLife = 0.25f;
            var target = new Vector2(3f, 4f);
            var spring = new CriticalSpring2D(Vector2.Zero, halfLife);
            for (int i = 0; i < k * 10; i++)
                spring.Step(target, halfLife / 10f);

            // From rest the remaining fraction is (1 + ωt)·e^(−ωt) with ωt = k·(ω·h).
            double x = k * s_OmegaTimesHalfLife;
            double bound = 5.0 * (1.0 + x) * Math.Exp(-x);
            Assert.That(Vector2.Distance(spring.Position, target), Is.EqualTo(bound).Within(1e-4 + 1e-4 * bound));
            if (k >= 10)
                Assert.That(Vector2.Distance(spring.Position, target), Is.LessThan(1e-5f));
        }

        static readonly TestCaseData[] s_HalfLifeCounts =
        {
            new TestCaseData(2).SetName("Step_AfterTwoHalfLives_WithinClosedFormBound"),
            new TestCaseData(5).SetName("Step_AfterFiveHalfLives_WithinClosedFormBound"),
            new TestCaseData(10).SetName("Step_AfterTenHalfLives_Converged"),
        };

        static readonly TestCaseData[] s_IgnoredSteps =
        {
            new TestCaseData(0f).SetName("Step_ZeroDeltaTime_NothingChanges"),
            new TestCaseData(-0.1f).SetName("Step_NegativeDeltaTime_NothingChanges"),
            new TestCaseData(float.NaN).SetName("Step_NaNDeltaTime_NothingChanges"),
        };

        [TestCaseSource(nameof(s_IgnoredSteps))]
        public void Step_NonPositiveDeltaTime_NothingChanges(float dt)
        {
            var spring = new CriticalSpring2D(new Vector2(1f, 1f), 0.2f) { Velocity = new Vector2(2f, -1f) };
            spring.Step(new Vector2(5f, 5f), dt);

            Assert.That(spring.Position, Is.EqualTo(new Vector2(1f, 1f)));
            Assert.That(spring.Velocity, Is.EqualTo(new Vector2(2f, -1f)));
        }

        static readonly TestCaseData[] s_HugeSteps =
        {
            new TestCaseData(1e6f).SetName("Step_HugeDeltaTime_AtTargetAtRest"),
            new TestCaseData(float.MaxValue).SetName("Step_MaxFloatDeltaTime_AtTargetAtRest"),
            new TestCaseData(float.PositiveInfinity).SetName("Step_InfiniteDeltaTime_AtTargetAtRest"),
        };

        [TestCaseSource(nameof(s_HugeSteps))]
        public void Step_HugeDeltaTime_AtTargetAtRest(float dt)
        {
            var spring = new CriticalSpring2D(new Vector2(1e6f, -1e6f), 0.2f) { Velocity = new Vector2(1e7f, 3e7f) };
            var target = new Vector2(5f, 5f);
            spring.Step(target, dt);

            Assert.That(Vector2.Distance(spring.Position, target), Is.LessThan(1e-5f));
            Assert.That(spring.Velocity.Length(), Is.LessThan(1e-5f));
        }

        [Test]
        public void Step_NaNTarget_StateUnchanged()
        {
            var spring = new CriticalSpring2D(new Vector2(1f, 2f), 0.2f);
            spring.Step(new Vector2(float.NaN, 0f), 0.1f);

            Assert.That(spring.Position, Is.EqualTo(new Vector2(1f, 2f)));
        }

        static readonly TestCaseData[] s_SnapCases =
        {
            new TestCaseData(0f, 0f).SetName("Step_ZeroHalfLife_SnapsToTarget"),
            new TestCaseData(float.NaN, 0f).SetName("Step_NaNHalfLife_SnapsToTarget"),
            new TestCaseData(0.2f, float.NaN).SetName("Step_NaNPosition_SnapsToTarget"),
        };

        [TestCaseSource(nameof(s_SnapCases))]
        public void Step_UnusableHalfLifeOrState_SnapsToTarget(float halfLife, float startX)
        {
            var spring = new CriticalSpring2D(new Vector2(startX, 0f), halfLife) { Velocity = new Vector2(1f, 1f) };
            var target = new Vector2(-2f, 3f);
            Vector2 returned = spring.Step(target, 0.016f);

            Assert.That(returned, Is.EqualTo(target));
            Assert.That(spring.Position, Is.EqualTo(target));
            Assert.That(spring.Velocity, Is.EqualTo(Vector2.Zero));
        }

        static double ClosedForm(double x0, double v0, double target, double omega, double t)
        {
            double e0 = x0 - target;
            return target + (e0 + (v0 + omega * e0) * t) * Math.Exp(-omega * t);
        }

        static double SolveHalfLifeConstant()
        {
            double lo = 1.0, hi = 3.0; // (1 + x)e^(−x) falls from 0.74 to 0.20 on [1, 3]
            for (int i = 0; i < 100; i++)
            {
                double mid = 0.5 * (lo + hi);
                if ((1.0 + mid) * Math.Exp(-mid) > 0.5)
                    lo = mid;
                else
                    hi = mid;
            }

            return 0.5 * (lo + hi);
        }
    }
}
