using System;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Display;

namespace Touchdown.Tests.Display
{
    public class SetupChecksTests
    {
        static readonly TestCaseData[] s_StepCases =
        {
            new TestCaseData(0.02f, 0.02f, false).SetName("StepFarFromFixedDeltaTime_Equal_False"),
            new TestCaseData(0.024f, 0.02f, false).SetName("StepFarFromFixedDeltaTime_TwentyPercentLonger_False"),
            new TestCaseData(0.026f, 0.02f, true).SetName("StepFarFromFixedDeltaTime_ThirtyPercentLonger_True"),
            new TestCaseData(0.014f, 0.02f, true).SetName("StepFarFromFixedDeltaTime_ThirtyPercentShorter_True"),
            new TestCaseData(0.1f, 0.02f, true).SetName("StepFarFromFixedDeltaTime_FiveTimes_True"),
            new TestCaseData(float.NaN, 0.02f, false).SetName("StepFarFromFixedDeltaTime_NaNStep_False"),
            new TestCaseData(0.02f, 0f, false).SetName("StepFarFromFixedDeltaTime_ZeroFixedStep_False"),
            new TestCaseData(float.PositiveInfinity, 0.02f, false).SetName("StepFarFromFixedDeltaTime_InfiniteStep_False"),
        };

        [TestCaseSource(nameof(s_StepCases))]
        public void StepFarFromFixedDeltaTime_Steps_WarnsBeyondTolerance(float timeStep, float fixedDeltaTime, bool expected)
        {
            Assert.That(SetupChecks.StepFarFromFixedDeltaTime(timeStep, fixedDeltaTime), Is.EqualTo(expected));
        }

        static readonly TestCaseData[] s_MaskCases =
        {
            new TestCaseData(1 << 8, 8, true).SetName("MaskIncludesLayer_OwnBitSet_True"),
            new TestCaseData(~(1 << 8), 8, false).SetName("MaskIncludesLayer_OwnBitClear_False"),
            new TestCaseData(-1, 31, true).SetName("MaskIncludesLayer_EverythingTopLayer_True"),
            new TestCaseData(-1, 32, false).SetName("MaskIncludesLayer_LayerAbove31_False"),
            new TestCaseData(-1, -1, false).SetName("MaskIncludesLayer_NegativeLayer_False"),
        };

        [TestCaseSource(nameof(s_MaskCases))]
        public void MaskIncludesLayer_MaskAndLayer_Bit(int mask, int layer, bool expected)
        {
            Assert.That(SetupChecks.MaskIncludesLayer(mask, layer), Is.EqualTo(expected));
        }

        [Test]
        public void TurnedHalfExtents_QuarterTurn_SwapsSides()
        {
            Vector2 half = SetupChecks.TurnedHalfExtents(new Vector2(0.5f, 1f), 90f);
            Assert.That(half.X, Is.EqualTo(1f).Within(1e-6f));
            Assert.That(half.Y, Is.EqualTo(0.5f).Within(1e-6f));
        }

        [Test]
        public void TurnedHalfExtents_EighthTurnOfSquare_HalfDiagonal()
        {
            // A square of half side 1 turned 45° reaches its corner: √2 along each axis.
            Vector2 half = SetupChecks.TurnedHalfExtents(new Vector2(1f, 1f), 45f);
            Assert.That(half.X, Is.EqualTo(Math.Sqrt(2.0)).Within(1e-5));
            Assert.That(half.Y, Is.EqualTo(Math.Sqrt(2.0)).Within(1e-5));
        }

        [Test]
        public void TurnedHalfExtents_NaNAngle_Unturned()
        {
            Vector2 half = SetupChecks.TurnedHalfExtents(new Vector2(-0.5f, 2f), float.NaN);
            Assert.That(half.X, Is.EqualTo(0.5f));
            Assert.That(half.Y, Is.EqualTo(2f));
        }

        static readonly TestCaseData[] s_ProbeCases =
        {
            new TestCaseData(new Vector2(0f, 0f), new Vector2(0.5f, 1f), false).SetName("ProbeExceedsBody_SameBox_False"),
            new TestCaseData(new Vector2(0f, 0f), new Vector2(0.4f, 0.9f), false).SetName("ProbeExceedsBody_Smaller_False"),
            new TestCaseData(new Vector2(0f, 0f), new Vector2(0.505f, 1f), false).SetName("ProbeExceedsBody_WiderWithinTolerance_False"),
            new TestCaseData(new Vector2(0f, 0f), new Vector2(0.6f, 1f), true).SetName("ProbeExceedsBody_Wider_True"),
            new TestCaseData(new Vector2(0f, -0.2f), new Vector2(0.5f, 1f), true).SetName("ProbeExceedsBody_SameSizeShiftedDown_True"),
            new TestCaseData(new Vector2(0f, -0.5f), new Vector2(0.2f, 0.2f), false).SetName("ProbeExceedsBody_SmallFootProbeInside_False"),
            new TestCaseData(new Vector2(float.NaN, 0f), new Vector2(9f, 9f), false).SetName("ProbeExceedsBody_NaN_False"),
        };

        [TestCaseSource(nameof(s_ProbeCases))]
        public void ProbeExceedsBody_ProbeAgainstHalfByOneBody_Expected(Vector2 probeCentre, Vector2 probeHalf, bool expected)
        {
            bool exceeds = SetupChecks.ProbeExceedsBody(probeCentre, probeHalf, Vector2.Zero, new Vector2(0.5f, 1f), 0.01f);
            Assert.That(exceeds, Is.EqualTo(expected));
        }
    }
}
