using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Samples.LandingLegs.Tests
{
    public class TwoBoneIkTests
    {
        const float k_Tol = 1e-5f;

        static IEnumerable<TestCaseData> ReachableCases()
        {
            yield return new TestCaseData(new Vector2(0f, 0f), 1f, 1f, new Vector2(1.2f, -0.8f), BendDirection.CounterClockwise)
                .SetName("Solve_ReachableEqualBonesCcw_EndOnTarget");
            yield return new TestCaseData(new Vector2(2f, 3f), 0.7f, 0.4f, new Vector2(2.3f, 2.2f), BendDirection.Clockwise)
                .SetName("Solve_ReachableLongUpperCw_EndOnTarget");
            yield return new TestCaseData(new Vector2(-1f, 5f), 0.5f, 1.3f, new Vector2(-1.9f, 4.1f), BendDirection.CounterClockwise)
                .SetName("Solve_ReachableLongLowerCcw_EndOnTarget");
            yield return new TestCaseData(new Vector2(10f, -4f), 0.45f, 0.5f, new Vector2(10.6f, -4.5f), BendDirection.Clockwise)
                .SetName("Solve_ReachableOffsetRootCw_EndOnTarget");
        }

        [TestCaseSource(nameof(ReachableCases))]
        public void Solve_Reachable(Vector2 root, float l1, float l2, Vector2 target, BendDirection bend)
        {
            TwoBonePose pose = TwoBoneIk.Solve(root, l1, l2, target, bend);

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.Reached));
            Assert.That(pose.Reachable, Is.True);
            AssertNear(pose.End, target, k_Tol);
            Assert.That(Vector2.Distance(pose.Joint, root), Is.EqualTo(l1).Within(k_Tol));
            Assert.That(Vector2.Distance(pose.End, pose.Joint), Is.EqualTo(l2).Within(k_Tol));

            float cross = Cross(target - root, pose.Joint - root);
            if (bend == BendDirection.CounterClockwise)
                Assert.That(cross, Is.GreaterThan(0f), "knee must lie left of root→target");
            else
                Assert.That(cross, Is.LessThan(0f), "knee must lie right of root→target");

            // The angles reproduce the positions (forward kinematics), and the knee turn is π minus the interior angle at the
            // joint from the law of cosines, with the sign opposite to the bend.
            AssertNear(pose.Joint, root + l1 * Dir(pose.UpperAngle), k_Tol);
            AssertNear(pose.End, pose.Joint + l2 * Dir(pose.LowerAngle), k_Tol);
            double d2 = Vector2.DistanceSquared(root, target);
            double interior = Math.Acos((l1 * l1 + l2 * l2 - d2) / (2.0 * l1 * l2));
            double expectedKnee = (bend == BendDirection.CounterClockwise ? -1.0 : 1.0) * (Math.PI - interior);
            Assert.That(pose.KneeAngle, Is.EqualTo(expectedKnee).Within(1e-4));
        }

        [Test]
        public void Solve_TargetAtFullExtension_ReachedAndStraight()
        {
            TwoBonePose pose = TwoBoneIk.Solve(Vector2.Zero, 0.6f, 0.4f, new Vector2(0f, -1f), BendDirection.CounterClockwise);

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.Reached));
            AssertNear(pose.Joint, new Vector2(0f, -0.6f), k_Tol);
            AssertNear(pose.End, new Vector2(0f, -1f), k_Tol);
            Assert.That(pose.KneeAngle, Is.EqualTo(0f).Within(1e-3f));
        }

        [Test]
        public void Solve_TargetTooFar_FullyExtendedAlongTargetDirection()
        {
            var root = new Vector2(1f, 1f);
            TwoBonePose pose = TwoBoneIk.Solve(root, 0.5f, 0.3f, new Vector2(4f, 5f), BendDirection.Clockwise);

            // root→target = (3, 4), length 5, unit (0.6, 0.8).
            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.TooFar));
            Assert.That(pose.Reachable, Is.False);
            AssertNear(pose.Joint, new Vector2(1.3f, 1.4f), k_Tol);
            AssertNear(pose.End, new Vector2(1.48f, 1.64f), k_Tol);
            Assert.That(pose.UpperAngle, Is.EqualTo(Math.Atan2(0.8, 0.6)).Within(k_Tol));
            Assert.That(pose.KneeAngle, Is.EqualTo(0f).Within(k_Tol));
        }

        [Test]
        public void Solve_TooCloseLongUpper_FoldedWithEndBeyondTarget()
        {
            TwoBonePose pose = TwoBoneIk.Solve(Vector2.Zero, 1f, 0.4f, new Vector2(0.1f, 0f), BendDirection.CounterClockwise);

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.TooClose));
            AssertNear(pose.Joint, new Vector2(1f, 0f), k_Tol);
            AssertNear(pose.End, new Vector2(0.6f, 0f), k_Tol);
            Assert.That(Math.Abs(pose.KneeAngle), Is.EqualTo(Math.PI).Within(1e-5));
        }

        [Test]
        public void Solve_TooCloseLongLower_UpperPointsAwayAndEndAtDifference()
        {
            TwoBonePose pose = TwoBoneIk.Solve(Vector2.Zero, 0.4f, 1f, new Vector2(0.1f, 0f), BendDirection.Clockwise);

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.TooClose));
            AssertNear(pose.Joint, new Vector2(-0.4f, 0f), k_Tol);
            AssertNear(pose.End, new Vector2(0.6f, 0f), k_Tol);
        }

        [Test]
        public void Solve_BendFlipped_KneeMirroredAcrossRootTargetLine()
        {
            var root = new Vector2(0.5f, 2f);
            var target = new Vector2(1.1f, 0.9f);
            TwoBonePose ccw = TwoBoneIk.Solve(root, 0.8f, 0.7f, target, BendDirection.CounterClockwise);
            TwoBonePose cw = TwoBoneIk.Solve(root, 0.8f, 0.7f, target, BendDirection.Clockwise);

            Vector2 u = Vector2.Normalize(target - root);
            Vector2 v = ccw.Joint - root;
            Vector2 mirrored = root + 2f * Vector2.Dot(v, u) * u - v;
            AssertNear(cw.Joint, mirrored, k_Tol);
            AssertNear(cw.End, target, k_Tol);
            Assert.That(cw.KneeAngle, Is.EqualTo(-ccw.KneeAngle).Within(k_Tol));
            Assert.That(Vector2.Distance(cw.Joint, ccw.Joint), Is.GreaterThan(0.1f));
        }

        [Test]
        public void Solve_ZeroUpperBone_LowerBonePointsAtTarget()
        {
            var root = new Vector2(2f, 2f);
            TwoBonePose pose = TwoBoneIk.Solve(root, 0f, 1f, root + new Vector2(3f, 4f), BendDirection.CounterClockwise);

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.TooFar));
            AssertNear(pose.Joint, root, k_Tol);
            AssertNear(pose.End, root + new Vector2(0.6f, 0.8f), k_Tol);
            Assert.That(pose.UpperAngle, Is.EqualTo(Math.Atan2(0.8, 0.6)).Within(k_Tol));
        }

        [Test]
        public void Solve_ZeroLowerBoneTargetClose_EndAtUpperLengthAlongTarget()
        {
            TwoBonePose pose = TwoBoneIk.Solve(Vector2.Zero, 1f, 0f, new Vector2(0f, 0.5f), BendDirection.Clockwise);

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.TooClose));
            AssertNear(pose.Joint, new Vector2(0f, 1f), k_Tol);
            AssertNear(pose.End, new Vector2(0f, 1f), k_Tol);
        }

        [Test]
        public void Solve_BothBonesZero_EveryPointAtRoot()
        {
            var root = new Vector2(-3f, 7f);
            TwoBonePose far = TwoBoneIk.Solve(root, 0f, 0f, new Vector2(1f, 1f), BendDirection.CounterClockwise);
            TwoBonePose onRoot = TwoBoneIk.Solve(root, 0f, 0f, root, BendDirection.CounterClockwise);

            Assert.That(far.Status, Is.EqualTo(TwoBoneIkStatus.TooFar));
            AssertNear(far.Joint, root, 0f);
            AssertNear(far.End, root, 0f);
            Assert.That(onRoot.Status, Is.EqualTo(TwoBoneIkStatus.Reached));
            AssertNear(onRoot.End, root, 0f);
        }

        [Test]
        public void Solve_TargetAtRootEqualBones_FoldedPerpendicularToDefaultDown()
        {
            var root = new Vector2(1f, 1f);
            TwoBonePose pose = TwoBoneIk.Solve(root, 1f, 1f, root, BendDirection.CounterClockwise);

            // Fallback root→target is −Y; the upper bone turns +90° from it (to +X) and the lower bone folds back onto the root.
            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.Reached));
            AssertNear(pose.Joint, new Vector2(2f, 1f), k_Tol);
            AssertNear(pose.End, root, k_Tol);
            Assert.That(pose.KneeAngle, Is.EqualTo(-Math.PI).Within(1e-5));
        }

        [Test]
        public void Solve_TargetAtRootUnequalBones_UsesCallerFallbackDirection()
        {
            TwoBonePose pose = TwoBoneIk.Solve(Vector2.Zero, 1f, 0.5f, Vector2.Zero, BendDirection.Clockwise, new Vector2(5f, 0f));

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.TooClose));
            AssertNear(pose.Joint, new Vector2(1f, 0f), k_Tol);
            AssertNear(pose.End, new Vector2(0.5f, 0f), k_Tol);
        }

        static IEnumerable<TestCaseData> InvalidCases()
        {
            var ok = new Vector2(1f, 2f);
            yield return new TestCaseData(new Vector2(float.NaN, 0f), 1f, 1f, ok).SetName("Solve_NaNRoot_FiniteFallback");
            yield return new TestCaseData(ok, 1f, 1f, new Vector2(0f, float.NaN)).SetName("Solve_NaNTarget_FiniteFallback");
            yield return new TestCaseData(ok, float.NaN, 1f, Vector2.Zero).SetName("Solve_NaNUpperLength_FiniteFallback");
            yield return new TestCaseData(ok, 1f, float.PositiveInfinity, Vector2.Zero).SetName("Solve_InfiniteLowerLength_FiniteFallback");
            yield return new TestCaseData(ok, -1f, 1f, Vector2.Zero).SetName("Solve_NegativeLength_FiniteFallback");
            yield return new TestCaseData(ok, 1f, 1f, new Vector2(1e30f, 0f)).SetName("Solve_HugeTarget_FiniteFallback");
            yield return new TestCaseData(new Vector2(float.NegativeInfinity, 0f), float.NaN, 1f, new Vector2(float.NaN, 0f))
                .SetName("Solve_EverythingBad_FiniteFallback");
        }

        [TestCaseSource(nameof(InvalidCases))]
        public void Solve_InvalidInput(Vector2 root, float l1, float l2, Vector2 target)
        {
            TwoBonePose pose = TwoBoneIk.Solve(root, l1, l2, target, BendDirection.CounterClockwise);

            Assert.That(pose.Status, Is.EqualTo(TwoBoneIkStatus.InvalidInput));
            Assert.That(Finite.IsFinite(pose.Root) && Finite.IsFinite(pose.Joint) && Finite.IsFinite(pose.End), Is.True);
            Assert.That(Finite.IsFinite(pose.UpperAngle) && Finite.IsFinite(pose.KneeAngle), Is.True);
        }

        [Test]
        public void Solve_NaNTarget_StraightLimbDownFromRoot()
        {
            var root = new Vector2(1f, 2f);
            TwoBonePose pose = TwoBoneIk.Solve(root, 0.5f, 0.25f, new Vector2(float.NaN, 0f), BendDirection.Clockwise);

            AssertNear(pose.Joint, new Vector2(1f, 1.5f), k_Tol);
            AssertNear(pose.End, new Vector2(1f, 1.25f), k_Tol);
            Assert.That(pose.UpperAngle, Is.EqualTo(-Math.PI / 2).Within(k_Tol));
        }

        static float Cross(Vector2 a, Vector2 b) => a.X * b.Y - a.Y * b.X;

        static Vector2 Dir(float angle) => new Vector2((float)Math.Cos(angle), (float)Math.Sin(angle));

        static void AssertNear(Vector2 actual, Vector2 expected, float tolerance)
        {
            Assert.That(actual.X, Is.EqualTo(expected.X).Within(tolerance), "x");
            Assert.That(actual.Y, Is.EqualTo(expected.Y).Within(tolerance), "y");
        }
    }
}
