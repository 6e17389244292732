using System;
using NUnit.Framework;
using Touchdown.Display;

namespace Touchdown.Tests.Display
{
    public class LandingLabelTests
    {
        static string Format(LandingStatus status, SurfaceKind surface, float seconds, int step)
        {
            var buffer = new char[LandingLabel.MaxLength];
            int length = LandingLabel.Format(buffer, status, surface, seconds, step);
            return new string(buffer, 0, length);
        }

        static readonly TestCaseData[] s_FormatCases =
        {
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, 0.42f, 21, "0.42 s \u00B7 step 21").SetName("Format_LandedOnGround_TimeAndStep"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Wall, 1.5f, 75, "1.50 s \u00B7 step 75 \u00B7 wall").SetName("Format_LandedOnWall_AddsWall"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ceiling, 12.3456f, 618, "12.35 s \u00B7 step 618 \u00B7 ceiling").SetName("Format_LandedOnCeiling_AddsCeiling"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, 0f, 0, "0.00 s \u00B7 step 0").SetName("Format_ZeroTime_Zeros"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, 0.125f, 7, "0.13 s \u00B7 step 7").SetName("Format_ExactHalfHundredth_RoundsAwayFromZero"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, 0.004f, 1, "0.00 s \u00B7 step 1").SetName("Format_BelowHalfHundredth_RoundsDown"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, -3f, -2, "0.00 s \u00B7 step 0").SetName("Format_NegativeInputs_CountAsZero"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, float.NaN, 3, "\u2013 s \u00B7 step 3").SetName("Format_NaNTime_Dash"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, float.PositiveInfinity, 3, "\u221E s \u00B7 step 3").SetName("Format_InfiniteTime_Infinity"),
            new TestCaseData(LandingStatus.StartedInside, SurfaceKind.Ground, 0f, 0, "touching").SetName("Format_StartedInsideGround_Touching"),
            new TestCaseData(LandingStatus.StartedInside, SurfaceKind.Wall, 0f, 0, "touching \u00B7 wall").SetName("Format_StartedInsideWall_TouchingWall"),
            new TestCaseData(LandingStatus.NoLanding, SurfaceKind.None, 10f, 500, "no landing in 10.00 s").SetName("Format_NoLanding_Window"),
            new TestCaseData(LandingStatus.Stationary, SurfaceKind.None, 0f, 0, "not moving").SetName("Format_Stationary_NotMoving"),
            new TestCaseData(LandingStatus.LeftWorld, SurfaceKind.None, 3f, 9, "leaves the world").SetName("Format_LeftWorld_Reason"),
            new TestCaseData(LandingStatus.InvalidLaunch, SurfaceKind.None, 0f, 0, "invalid launch").SetName("Format_InvalidLaunch_Reason"),
            new TestCaseData(LandingStatus.InvalidSettings, SurfaceKind.Ground, 1f, 4, "invalid settings").SetName("Format_InvalidSettings_ReasonWithoutSurface"),
            new TestCaseData(LandingStatus.UnsupportedProbe, SurfaceKind.None, 0f, 0, "unsupported probe").SetName("Format_UnsupportedProbe_Reason"),
            new TestCaseData(LandingStatus.None, SurfaceKind.Ground, 1f, 4, "").SetName("Format_NoPrediction_Empty"),
        };

        [TestCaseSource(nameof(s_FormatCases))]
        public void Format_Prediction_Text(LandingStatus status, SurfaceKind surface, float seconds, int step, string expected)
        {
            Assert.That(Format(status, surface, seconds, step), Is.EqualTo(expected));
        }

        [Test]
        public void Format_LongestLanding_FitsMaxLength()
        {
            string text = Format(LandingStatus.Landed, SurfaceKind.Ceiling, LandingLabel.MaxShownSeconds, int.MaxValue);
            Assert.That(text, Is.EqualTo("99999.99 s \u00B7 step 2147483647 \u00B7 ceiling"));
            Assert.That(text.Length, Is.LessThanOrEqualTo(LandingLabel.MaxLength));
        }

        [Test]
        public void Format_ShortBuffer_TruncatesWithoutThrowing()
        {
            var buffer = new char[5];
            int length = LandingLabel.Format(buffer, LandingStatus.Landed, SurfaceKind.Ground, 0.42f, 21);
            Assert.That(length, Is.EqualTo(5));
            Assert.That(new string(buffer), Is.EqualTo("0.42 "));
        }

        [Test]
        public void Format_EmptyBuffer_WritesNothing()
        {
            Assert.That(LandingLabel.Format(Span<char>.Empty, LandingStatus.NoLanding, SurfaceKind.None, 1f, 0), Is.EqualTo(0));
        }
    }
}
