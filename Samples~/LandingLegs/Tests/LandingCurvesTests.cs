using System;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Samples.LandingLegs.Tests
{
    public class LandingCurvesTests
    {
        const float k_Lead = 0.25f;

        static readonly TestCaseData[] s_BlendWeightOutsideWindowBeforeZeroCases =
        {
            new TestCaseData(0.25f).SetName("BlendWeight_AtLeadTime_Zero"),
            new TestCaseData(0.26f).SetName("BlendWeight_BeforeLeadWindow_Zero"),
            new TestCaseData(100f).SetName("BlendWeight_FarBeforeLanding_Zero"),
            new TestCaseData(float.PositiveInfinity).SetName("BlendWeight_InfiniteTimeToLand_Zero"),
            new TestCaseData(float.NaN).SetName("BlendWeight_NaNTimeToLand_Zero"),
        };

        [TestCaseSource(nameof(s_BlendWeightOutsideWindowBeforeZeroCases))]
        public void BlendWeight_OutsideWindowBefore_Zero(float timeToLand)
        {
            Assert.That(LandingCurves.BlendWeight(timeToLand, k_Lead), Is.EqualTo(0f));
        }

        static readonly TestCaseData[] s_BlendWeightAtOrAfterTouchdownOneCases =
        {
            new TestCaseData(0f).SetName("BlendWeight_AtTouchdown_One"),
            new TestCaseData(-1f).SetName("BlendWeight_AfterTouchdown_One"),
        };

        [TestCaseSource(nameof(s_BlendWeightAtOrAfterTouchdownOneCases))]
        public void BlendWeight_AtOrAfterTouchdown_One(float timeToLand)
        {
            Assert.That(LandingCurves.BlendWeight(timeToLand, k_Lead), Is.EqualTo(1f));
        }

        static readonly TestCaseData[] s_BlendWeightInsideWindowMatchesSmoothstepCases =
        {
            new TestCaseData(0.25f).SetName("BlendWeight_QuarterIntoWindow_MatchesSmoothstep"),
            new TestCaseData(0.5f).SetName("BlendWeight_HalfIntoWindow_MatchesSmoothstep"),
            new TestCaseData(0.9f).SetName("BlendWeight_NearTouchdown_MatchesSmoothstep"),
        };

        [TestCaseSource(nameof(s_BlendWeightInsideWindowMatchesSmoothstepCases))]
        public void BlendWeight_InsideWindow_MatchesSmoothstep(float fraction)
        {
            double x = fraction;
            double expected = 3.0 * x * x - 2.0 * x * x * x;
            float timeToLand = (float)(k_Lead * (1.0 - x));
            Assert.That(LandingCurves.BlendWeight(timeToLand, k_Lead), Is.EqualTo(expected).Within(1e-5));
        }

        [Test]
        public void BlendWeight_SweepTowardTouchdown_MonotoneNonDecreasing()
        {
            float previous = -1f;
            for (int i = 0; i <= 2000; i++)
            {
                float timeToLand = (k_Lead + 0.1f) - i * (k_Lead + 0.2f) / 2000f;
                float w = LandingCurves.BlendWeight(timeToLand, k_Lead);
                Assert.That(w, Is.GreaterThanOrEqualTo(previous), $"at t = {timeToLand}");
                Assert.That(w, Is.InRange(0f, 1f));
                previous = w;
            }
        }

        static readonly TestCaseData[] s_BlendWeightAtWindowEndDerivativeContinuousCases =
        {
            new TestCaseData(0.25f).SetName("BlendWeight_AtWindowStart_DerivativeContinuous"),
            new TestCaseData(0f).SetName("BlendWeight_AtTouchdown_DerivativeContinuous"),
        };

        [TestCaseSource(nameof(s_BlendWeightAtWindowEndDerivativeContinuousCases))]
        public void BlendWeight_AtWindowEnd_DerivativeContinuous(float edge)
        {
            // One-sided difference quotients on either side of the edge; outside the window the weight is constant, so both
            // must be ≈ 0. A linear ramp would give 1/lead = 4 per second inside.
            const float h = 1e-4f;
            float inside = edge > 0f ? edge - h : edge + h;
            float outside = edge > 0f ? edge + h : edge - h;
            float w0 = LandingCurves.BlendWeight(edge, k_Lead);
            float slopeInside = (LandingCurves.BlendWeight(inside, k_Lead) - w0) / h;
            float slopeOutside = (LandingCurves.BlendWeight(outside, k_Lead) - w0) / h;
            Assert.That(slopeOutside, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(slopeInside, Is.EqualTo(slopeOutside).Within(0.02f));
        }

        [Test]
        public void BlendWeight_InvalidLead_StepAtTouchdown()
        {
            Assert.That(LandingCurves.BlendWeight(0.01f, 0f), Is.EqualTo(0f));
            Assert.That(LandingCurves.BlendWeight(0f, float.NaN), Is.EqualTo(1f));
        }

        static readonly TestCaseData[] s_CrouchPeakDepthSpeedsCases =
        {
            new TestCaseData(1f, 0.04f).SetName("CrouchPeakDepth_SlowImpact_ProportionalToSpeed"),
            new TestCaseData(2f, 0.08f).SetName("CrouchPeakDepth_TwiceTheSpeed_TwiceTheDepth"),
            new TestCaseData(5f, 0.2f).SetName("CrouchPeakDepth_FastImpactBelowCap_ProportionalToSpeed"),
            new TestCaseData(20f, 0.3f).SetName("CrouchPeakDepth_ImpactBeyondCap_ClampedToMax"),
            new TestCaseData(0f, 0f).SetName("CrouchPeakDepth_NoImpact_Zero"),
            new TestCaseData(-3f, 0f).SetName("CrouchPeakDepth_NegativeSpeed_Zero"),
            new TestCaseData(float.NaN, 0f).SetName("CrouchPeakDepth_NaNSpeed_Zero"),
        };

        [TestCaseSource(nameof(s_CrouchPeakDepthSpeedsCases))]
        public void CrouchPeakDepth_Speeds(float speed, float expected)
        {
            Assert.That(LandingCurves.CrouchPeakDepth(speed, 0.04f, 0.3f), Is.EqualTo(expected).Within(1e-6f));
        }

        [Test]
        public void CrouchDepth_OverRecovery_StartsAtZeroPeaksAtThirdEndsAtZero()
        {
            const float peak = 0.2f, recovery = 0.3f;
            Assert.That(LandingCurves.CrouchDepth(-0.1f, peak, recovery), Is.EqualTo(0f));
            Assert.That(LandingCurves.CrouchDepth(0f, peak, recovery), Is.EqualTo(0f));
            Assert.That(LandingCurves.CrouchDepth(recovery / 3f, peak, recovery), Is.EqualTo(peak).Within(1e-6f));
            Assert.That(LandingCurves.CrouchDepth(recovery, peak, recovery), Is.EqualTo(0f));
            Assert.That(LandingCurves.CrouchDepth(recovery + 1f, peak, recovery), Is.EqualTo(0f));
            Assert.That(LandingCurves.CrouchDepth(recovery * 0.999f, peak, recovery), Is.LessThan(1e-5f));

            float max = 0f;
            for (int i = 0; i <= 3000; i++)
            {
                float d = LandingCurves.CrouchDepth(i * recovery / 3000f, peak, recovery);
                Assert.That(d, Is.InRange(0f, peak + 1e-6f));
                max = Math.Max(max, d);
            }

            Assert.That(max, Is.EqualTo(peak).Within(1e-5f));
        }

        [Test]
        public void CrouchDepth_ViaSettings_ScalesWithNormalImpactSpeed()
        {
            LandingFootSettings settings = LandingFootSettings.Default;
            float t = settings.RecoveryTime / 3f;
            float slow = settings.CrouchDepth(t, 1f);
            float fast = settings.CrouchDepth(t, 3f);
            Assert.That(slow, Is.EqualTo(settings.CrouchPerSpeed * 1f).Within(1e-6f));
            Assert.That(fast, Is.EqualTo(3f * slow).Within(1e-6f));
            Assert.That(settings.CrouchDepth(t, 1000f), Is.EqualTo(settings.MaxCrouchDepth).Within(1e-6f));
        }

        [Test]
        public void CrouchDepth_NaNInputs_Zero()
        {
            Assert.That(LandingCurves.CrouchDepth(float.NaN, 0.2f, 0.3f), Is.EqualTo(0f));
            Assert.That(LandingCurves.CrouchDepth(0.1f, float.NaN, 0.3f), Is.EqualTo(0f));
            Assert.That(LandingCurves.CrouchDepth(0.1f, 0.2f, float.NaN), Is.EqualTo(0f));
        }

        [Test]
        public void NormalImpactSpeed_IntoAndAwayFromSurface_ApproachSpeedOnly()
        {
            var up = new Vector2(0f, 1f);
            Assert.That(LandingCurves.NormalImpactSpeed(new Vector2(3f, -4f), up), Is.EqualTo(4f).Within(1e-6f));
            Assert.That(LandingCurves.NormalImpactSpeed(new Vector2(3f, 4f), up), Is.EqualTo(0f));

            // 30° slope normal (−1/2, √3/2); straight-down velocity 2 has normal component 2·√3/2.
            var slope = new Vector2(-0.5f, (float)(Math.Sqrt(3.0) / 2.0));
            Assert.That(LandingCurves.NormalImpactSpeed(new Vector2(0f, -2f), slope), Is.EqualTo(Math.Sqrt(3.0)).Within(1e-6));
            Assert.That(LandingCurves.NormalImpactSpeed(new Vector2(float.NaN, 0f), up), Is.EqualTo(0f));
        }
    }
}
