using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Samples.LandingLegs.Tests
{
    public class LandingLegPoseTests
    {
        const float k_Tol = 1e-5f;
        const float k_Upper = 0.5f, k_Lower = 0.4f; // full leg 0.9
        static readonly Vector2 s_Up = new Vector2(0f, 1f);
        static readonly Vector2 s_Down = new Vector2(0f, -1f);

        static LandingLegSettings Settings(float airExtension, float maxHipDrop) =>
            new LandingLegSettings { AnkleHeight = 0.08f, AirExtension = airExtension, MaxHipDrop = maxHipDrop };

        [Test]
        public void Solve_WeightZero_TargetIsAirPoseAndSoleFacesUp()
        {
            var hip = new Vector2(1f, 2f);
            var slope = Vector2.Normalize(new Vector2(-0.5f, 1f));

            LandingLegSolution leg = LandingLegPose.Solve(Settings(0.8f, 0.12f), hip, k_Upper, k_Lower, s_Down,
                new Vector2(1.3f, 1.2f), slope, s_Up, 0f, BendDirection.CounterClockwise);

            // 0.8 of the 0.9 leg straight down: (1, 2 − 0.72).
            Assert.That(leg.Target.X, Is.EqualTo(1f));
            Assert.That(leg.Target.Y, Is.EqualTo(1.28f).Within(k_Tol));
            Assert.That(leg.SoleNormal.X, Is.EqualTo(0f));
            Assert.That(leg.SoleNormal.Y, Is.EqualTo(1f));
            Assert.That(leg.FootRotation, Is.EqualTo(0f));
            Assert.That(leg.Ik.Status, Is.EqualTo(TwoBoneIkStatus.Reached));
            AssertNear(leg.Ik.End, new Vector2(1f, 1.28f), k_Tol);
        }

        [Test]
        public void Solve_WeightZeroMirroredRestDirection_HangsAlongIt()
        {
            // A rest direction of (0.6, −0.8) facing −X is passed mirrored as (−0.6, −0.8); at full extension 0.9 · it.
            LandingLegSolution leg = LandingLegPose.Solve(Settings(1f, 0f), Vector2.Zero, k_Upper, k_Lower, new Vector2(-0.6f, -0.8f),
                new Vector2(3f, 3f), s_Up, s_Up, 0f, BendDirection.Clockwise);

            AssertNear(leg.Target, new Vector2(-0.54f, -0.72f), k_Tol);
        }

        [Test]
        public void Solve_WeightOneReachableAnkle_FootPlantedOnTarget()
        {
            var hip = new Vector2(0f, 1f);
            var ankle = new Vector2(0.3f, 0.4f); // 0.67 from the hip, within [0.1, 0.9]
            var normal = new Vector2(-0.6f, 0.8f);

            LandingLegSolution leg = LandingLegPose.Solve(Settings(0.8f, 0.12f), hip, k_Upper, k_Lower, s_Down, ankle, normal, s_Up, 1f,
                BendDirection.CounterClockwise);

            AssertNear(leg.Target, ankle, k_Tol);
            Assert.That(leg.Ik.Status, Is.EqualTo(TwoBoneIkStatus.Reached));
            AssertNear(leg.Ik.End, ankle, k_Tol);
            Assert.That(Vector2.Distance(leg.Ik.Joint, hip), Is.EqualTo(k_Upper).Within(k_Tol));
            AssertNear(leg.SoleNormal, normal, k_Tol);
            // +Y turned onto (−0.6, 0.8): counterclockwise by atan(0.6 / 0.8).
            Assert.That(leg.FootRotation, Is.EqualTo(Math.Atan2(0.6, 0.8)).Within(k_Tol));
        }

        [Test]
        public void Solve_WeightOneAnkleBeyondReach_StraightLegTowardIt()
        {
            var ankle = new Vector2(0f, -2f);

            LandingLegSolution leg = LandingLegPose.Solve(Settings(0.8f, 0.12f), Vector2.Zero, k_Upper, k_Lower, s_Down, ankle, s_Up,
                s_Up, 1f, BendDirection.CounterClockwise);

            AssertNear(leg.Target, ankle, k_Tol);
            Assert.That(leg.Ik.Status, Is.EqualTo(TwoBoneIkStatus.TooFar));
            AssertNear(leg.Ik.End, new Vector2(0f, -0.9f), k_Tol);
        }

        [Test]
        public void Solve_WeightHalf_TargetAndNormalHalfway()
        {
            // Air ankle (0, −0.72), planted (0.4, −0.6): midway (0.2, −0.66). Normal: (0, 1) and (1, 0) averaged, normalised.
            LandingLegSolution leg = LandingLegPose.Solve(Settings(0.8f, 0.12f), Vector2.Zero, k_Upper, k_Lower, s_Down,
                new Vector2(0.4f, -0.6f), new Vector2(1f, 0f), s_Up, 0.5f, BendDirection.CounterClockwise);

            AssertNear(leg.Target, new Vector2(0.2f, -0.66f), k_Tol);
            float h = (float)Math.Sqrt(0.5);
            AssertNear(leg.SoleNormal, new Vector2(h, h), k_Tol);
        }

        [Test]
        public void Solve_NaNAnkleAndUp_FiniteFallback()
        {
            var nan = new Vector2(float.NaN, float.NaN);

            LandingLegSolution leg = LandingLegPose.Solve(Settings(0.8f, 0.12f), Vector2.Zero, k_Upper, k_Lower, s_Down, nan, nan, nan,
                1f, BendDirection.CounterClockwise);

            Assert.That(leg.Ik.Status, Is.EqualTo(TwoBoneIkStatus.InvalidInput));
            Assert.That(float.IsNaN(leg.Ik.End.X) || float.IsNaN(leg.Ik.End.Y), Is.False);
            AssertNear(leg.SoleNormal, s_Up, 0f);
        }

        [Test]
        public void DropToReach_AnkleBelowAndBeside_HipEndsAtComfortableReach()
        {
            var hip = new Vector2(0f, 1f);
            var ankle = new Vector2(0.3f, 0f);

            float drop = LandingLegPose.DropToReach(hip, ankle, s_Up, 0.9f);

            // Pythagoras: with the hip lowered by d, 0.3² + (1 − d)² = R², R = 0.97 · 0.9.
            double r = 0.97 * 0.9;
            double expected = 1.0 - Math.Sqrt(r * r - 0.3 * 0.3);
            Assert.That(drop, Is.EqualTo(expected).Within(1e-5));
            Assert.That(Vector2.Distance(hip - s_Up * drop, ankle), Is.EqualTo(r).Within(1e-5));
        }

        [Test]
        public void DropToReach_AnkleWithinReach_Zero()
        {
            float drop = LandingLegPose.DropToReach(new Vector2(0f, 1f), new Vector2(0.2f, 0.5f), s_Up, 0.9f);

            Assert.That(drop, Is.EqualTo(0f));
        }

        [Test]
        public void DropToReach_AnkleTooFarSideways_DropsToAnkleHeight()
        {
            // 2 m to the side: no drop reaches, so the hip comes down level with the ankle (closest approach), 1 m.
            float drop = LandingLegPose.DropToReach(new Vector2(0f, 1f), new Vector2(2f, 0f), s_Up, 0.9f);

            Assert.That(drop, Is.EqualTo(1f).Within(k_Tol));
        }

        [Test]
        public void DropToReach_SidewaysGravity_MeasuredAlongUp()
        {
            // Up is +X: the ankle 1 m "below" the hip (−X) and 0.3 m beside it, as the first case turned a quarter.
            float drop = LandingLegPose.DropToReach(new Vector2(1f, 0f), new Vector2(0f, 0.3f), new Vector2(1f, 0f), 0.9f);

            double r = 0.97 * 0.9;
            Assert.That(drop, Is.EqualTo(1.0 - Math.Sqrt(r * r - 0.09)).Within(1e-5));
        }

        [Test]
        public void DropToReach_NaNAnkle_Zero()
        {
            float drop = LandingLegPose.DropToReach(Vector2.Zero, new Vector2(float.NaN, 0f), s_Up, 0.9f);

            Assert.That(drop, Is.EqualTo(0f));
        }

        static IEnumerable<TestCaseData> HipDropCases()
        {
            yield return new TestCaseData(1f, 0.05f, 0.02f, 0.12f, 0.05f).SetName("HipDrop_FrontNeedsMore_TakesFront");
            yield return new TestCaseData(1f, 0.02f, 0.07f, 0.12f, 0.07f).SetName("HipDrop_BackNeedsMore_TakesBack");
            yield return new TestCaseData(1f, 0.3f, 0.1f, 0.12f, 0.12f).SetName("HipDrop_NeededBeyondMax_ClampedToMax");
            yield return new TestCaseData(0.5f, 0.3f, 0.1f, 0.12f, 0.06f).SetName("HipDrop_HalfWeightBeyondMax_HalfTheMax");
            yield return new TestCaseData(0.25f, 0.08f, 0f, 0.12f, 0.02f).SetName("HipDrop_QuarterWeight_QuarterTheDrop");
            yield return new TestCaseData(0f, 0.3f, 0.3f, 0.12f, 0f).SetName("HipDrop_WeightZero_NoDrop");
            yield return new TestCaseData(2f, 0.05f, 0f, 0.12f, 0.05f).SetName("HipDrop_WeightAboveOne_TakenAsOne");
            yield return new TestCaseData(float.NaN, 0.05f, 0f, 0.12f, 0f).SetName("HipDrop_NaNWeight_NoDrop");
            yield return new TestCaseData(1f, float.NaN, 0.04f, 0.12f, 0.04f).SetName("HipDrop_NaNFrontDrop_UsesBack");
            yield return new TestCaseData(1f, 0.05f, 0f, -1f, 0f).SetName("HipDrop_NegativeMax_NoDrop");
        }

        [TestCaseSource(nameof(HipDropCases))]
        public void HipDrop_Table(float weight, float front, float back, float max, float expected)
        {
            float drop = LandingLegPose.HipDrop(Settings(0.8f, max), weight, front, back);

            Assert.That(drop, Is.EqualTo(expected).Within(1e-6f));
        }

        [Test]
        public void HipDrop_StepEdge_EqualsPythagoreanDeficitClamped()
        {
            // Front hip 1 m above an ankle 0.3 m ahead needs 1 − √(R² − 0.09) ≈ 0.20 m; the back ankle is within reach; max 0.12.
            var up = s_Up;
            float front = LandingLegPose.DropToReach(new Vector2(0f, 1f), new Vector2(0.3f, 0f), up, 0.9f);
            float back = LandingLegPose.DropToReach(new Vector2(0f, 1f), new Vector2(0f, 0.3f), up, 0.9f);

            float full = LandingLegPose.HipDrop(Settings(0.8f, 0.5f), 1f, front, back);
            float clamped = LandingLegPose.HipDrop(Settings(0.8f, 0.12f), 0.5f, front, back);

            double r = 0.97 * 0.9;
            Assert.That(full, Is.EqualTo(1.0 - Math.Sqrt(r * r - 0.09)).Within(1e-5));
            Assert.That(clamped, Is.EqualTo(0.06f).Within(1e-6f));
        }

        [Test]
        public void PlantedAnkle_TiltedFoot_AnkleHeightAlongNormal()
        {
            var foot = new FootTarget(new Vector2(2f, 1f), new Vector2(0.6f, 0.8f), 0f, true, 7);

            AssertNear(LandingLegPose.PlantedAnkle(foot, 0.1f), new Vector2(2.06f, 1.08f), k_Tol);
            AssertNear(LandingLegPose.PlantedAnkle(foot, float.NaN), new Vector2(2f, 1f), 0f);
        }

        static IEnumerable<TestCaseData> BendCases()
        {
            yield return new TestCaseData(BendDirection.CounterClockwise, true, BendDirection.CounterClockwise).SetName("FacingBend_CcwFacingRight_Ccw");
            yield return new TestCaseData(BendDirection.CounterClockwise, false, BendDirection.Clockwise).SetName("FacingBend_CcwFacingLeft_Cw");
            yield return new TestCaseData(BendDirection.Clockwise, true, BendDirection.Clockwise).SetName("FacingBend_CwFacingRight_Cw");
            yield return new TestCaseData(BendDirection.Clockwise, false, BendDirection.CounterClockwise).SetName("FacingBend_CwFacingLeft_Ccw");
            yield return new TestCaseData((BendDirection)77, false, BendDirection.Clockwise).SetName("FacingBend_UndefinedFacingLeft_MirrorsCcw");
        }

        [TestCaseSource(nameof(BendCases))]
        public void FacingBend_Table(BendDirection rest, bool facingRight, BendDirection expected)
        {
            Assert.That(LandingLegPose.FacingBend(rest, facingRight), Is.EqualTo(expected));
        }

        static void AssertNear(Vector2 actual, Vector2 expected, float tolerance)
        {
            Assert.That(actual.X, Is.EqualTo(expected.X).Within(tolerance), "x");
            Assert.That(actual.Y, Is.EqualTo(expected.Y).Within(tolerance), "y");
        }
    }
}
