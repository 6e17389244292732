using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// A <see cref="PathBend"/> must describe the samples it is made for: every true second difference of the float samples
    /// (in double, <see cref="BendRuns"/>) no longer than <see cref="PathBend.Size"/> and within <see cref="PathBend.Spread"/>
    /// of the segment 0 → <see cref="PathBend.Axis"/>; from the recurrence (<see cref="FixedStepIntegrator.PlainBend"/>) and
    /// measured (<see cref="BlockSearch.MeasuredBend"/>). The spans' sweeps built on it: <see cref="SpanSweepTests"/>.
    /// </summary>
    public class PathBendTests
    {
        const int k_Seed = 20261219;
        const int k_PlainRuns = 4000;
        const int k_ModerateRuns = 1000;
        const int k_MeasuredRuns = 3000;

        [Test]
        public void PlainBend_HoldsEverySecondDifference_AlongTheLongerAcceleration()
        {
            var random = new Random(k_Seed);
            var failures = new List<string>();
            int turning = 0;
            for (int run = 0; run < k_PlainRuns; run++)
            {
                BendRuns.Run r = BendRuns.Plain(random, false);
                string violation = BendRuns.Violation(r.Samples, r.Bend);
                if (violation != null)
                    failures.Add($"run {run} ({r.Case}): {violation}");
                // The axis is h²·a for the longer acceleration (rounded to float): the one the second differences reach.
                double longer = Math.Sqrt(r.LongerX * r.LongerX + r.LongerY * r.LongerY);
                double off = Math.Sqrt(Math.Pow(r.Bend.Axis.X - r.LongerX, 2) + Math.Pow(r.Bend.Axis.Y - r.LongerY, 2));
                if (!(off <= 1e-6 * longer))
                    failures.Add($"run {run} ({r.Case}): axis {r.Bend.Axis} is not h²·a_longer ({r.LongerX:R}, {r.LongerY:R})");
                if (r.Turns)
                    turning++;
            }
            Assert.That(failures, Is.Empty, $"seed {k_Seed}: {failures.Count} of {k_PlainRuns} runs; first: {(failures.Count > 0 ? failures[0] : "")}");
            TestContext.WriteLine($"{turning} of {k_PlainRuns} runs rise and fall");
            Assert.That(turning, Is.GreaterThan(k_PlainRuns / 5), $"seed {k_Seed}: runs that rise and then fall (both accelerations in one run)");
        }

        [Test]
        public void PlainBend_AtModerateCoordinates_IsTight()
        {
            // |x|, |v| ≤ 10, h ≥ 0.015 s, |g| ≥ 5: the rounding allowance is small against h²·|a|, so the spread is under
            // a percent of the axis and the size within a percent of it (the true second difference of the
            // steps under the longer acceleration a is h²·|a| to rounding).
            var random = new Random(k_Seed + 1);
            var failures = new List<string>();
            double widest = 0, loosest = 0;
            for (int run = 0; run < k_ModerateRuns; run++)
            {
                BendRuns.Run r = BendRuns.Plain(random, true);
                string violation = BendRuns.Violation(r.Samples, r.Bend);
                if (violation != null)
                    failures.Add($"run {run} ({r.Case}): {violation}");
                double axis = r.Bend.Axis.Length();
                widest = Math.Max(widest, r.Bend.Spread / axis);
                loosest = Math.Max(loosest, r.Bend.Size / axis - 1);
            }
            Assert.That(failures, Is.Empty, $"seed {k_Seed + 1}: {failures.Count} of {k_ModerateRuns} runs; first: {(failures.Count > 0 ? failures[0] : "")}");
            TestContext.WriteLine($"spread / |axis| ≤ {widest:G3}, size / |axis| − 1 ≤ {loosest:G3}");
            Assert.That(widest, Is.LessThan(0.01), $"seed {k_Seed + 1}: largest spread / |axis|");
            Assert.That(loosest, Is.LessThan(0.01), $"seed {k_Seed + 1}: largest size / |axis| − 1");
        }

        [Test]
        public void MeasuredBend_WithDampingTerminalSpeedCapAndAGust_HoldsEverySecondDifference()
        {
            var random = new Random(k_Seed + 2);
            var failures = new List<string>();
            int capped = 0, narrow = 0;
            for (int run = 0; run < k_MeasuredRuns; run++)
            {
                BendRuns.Run r = BendRuns.Measured(random);
                string violation = BendRuns.Violation(r.Samples, r.Bend);
                if (violation != null)
                    failures.Add($"run {run} ({r.Case}): {violation}");
                if (r.Capped)
                    capped++;
                if (r.Bend.Spread < 0.5 * r.Bend.Size)
                    narrow++;
            }
            Assert.That(failures, Is.Empty, $"seed {k_Seed + 2}: {failures.Count} of {k_MeasuredRuns} runs; first: {(failures.Count > 0 ? failures[0] : "")}");
            TestContext.WriteLine($"{capped} capped, {narrow} narrow of {k_MeasuredRuns}");
            Assert.That(capped, Is.GreaterThan(k_MeasuredRuns / 10), $"seed {k_Seed + 2}: runs where the cap scaled a step");
            Assert.That(narrow, Is.GreaterThan(k_MeasuredRuns / 5), $"seed {k_Seed + 2}: runs whose spread is under half the size (a direction worth using)");
        }

        [Test]
        public void MeasuredBend_OfPlainSamplesAtModerateCoordinates_IsTight()
        {
            // Plain steps measured from their samples (as a capped or hooked block is): the axis is the longest second
            // difference, so a rise and a fall acceleration of different sizes leave the shorter within it, and the spread
            // is rounding alone, under a percent of the axis.
            var random = new Random(k_Seed + 3);
            var failures = new List<string>();
            double widest = 0;
            for (int run = 0; run < k_ModerateRuns; run++)
            {
                BendRuns.Run r = BendRuns.Plain(random, true);
                PathBend bend = BlockSearch.MeasuredBend(r.Samples);
                string violation = BendRuns.Violation(r.Samples, bend);
                if (violation != null)
                    failures.Add($"run {run} ({r.Case}): {violation}");
                double longest = 0;
                for (int k = 1; k + 1 < r.Samples.Length; k++)
                {
                    (double x, double y) = BendRuns.SecondDifference(r.Samples, k);
                    longest = Math.Max(longest, Math.Sqrt(x * x + y * y));
                }
                if (!(bend.Axis.Length() >= longest * (1 - 1e-6)))
                    failures.Add($"run {run} ({r.Case}): axis {bend.Axis} shorter than the longest second difference {longest:R}");
                widest = Math.Max(widest, bend.Spread / bend.Axis.Length());
            }
            TestContext.WriteLine($"spread / |axis| ≤ {widest:G3}");
            Assert.That(failures, Is.Empty, $"seed {k_Seed + 3}: {failures.Count} of {k_ModerateRuns} runs; first: {(failures.Count > 0 ? failures[0] : "")}");
            Assert.That(widest, Is.LessThan(0.01), $"seed {k_Seed + 3}: largest spread / |axis|");
        }

        static IEnumerable<TestCaseData> DegenerateCases()
        {
            yield return new TestCaseData((object)new[] { new Vector2(1f, 2f), new Vector2(3f, -1f) }).SetName("MeasuredBend_TwoSamples_HoldsThem");
            yield return new TestCaseData((object)new[] { new Vector2(1f, 2f), new Vector2(1.5f, 2.25f), new Vector2(1.75f, 2f) })
                .SetName("MeasuredBend_ThreeSamples_HoldsThem");
            yield return new TestCaseData((object)new[] { new Vector2(7f, -3f), new Vector2(7f, -3f), new Vector2(7f, -3f), new Vector2(7f, -3f) })
                .SetName("MeasuredBend_AllSamplesEqual_HoldsThem");
            var drift = new Vector2[33];
            for (int k = 0; k < drift.Length; k++)
                drift[k] = new Vector2(123456.7f + 0.37f * k, -98.1f + 0.011f * k); // zero gravity: the differences are rounding alone
            yield return new TestCaseData((object)drift).SetName("MeasuredBend_ZeroGravityFarOff_HoldsTheRounding");
        }

        [TestCaseSource(nameof(DegenerateCases))]
        public void MeasuredBend_Degenerate(Vector2[] samples)
        {
            PathBend bend = BlockSearch.MeasuredBend(samples);
            Assert.That(BendRuns.Violation(samples, bend), Is.Null);
            Assert.That(bend.Size, Is.GreaterThanOrEqualTo(0.0));
            Assert.That(SpanSweepTests.SweepViolation(samples, bend, 0, samples.Length - 1, out _, out _), Is.Null, "the whole block's sweep");
        }

        [Test]
        public void PlainBend_ZeroGravity_HasNoAxis_AndHoldsTheRounding()
        {
            var settings = PredictionSettings.Default;
            var body = new FixedStepIntegrator(new LaunchState(new Vector2(5e5f, -3e5f), new Vector2(13.3f, -7.1f), Vector2.Zero), settings);
            var hook = new NoExtraAcceleration();
            var samples = new Vector2[33];
            samples[0] = body.Position;
            Vector2 start = body.Velocity;
            for (int k = 1; k < samples.Length; k++)
            {
                body.Step(ref hook);
                samples[k] = body.Position;
            }
            PathBend bend = body.PlainBend(samples[0], start, body.Velocity, 32);
            Assert.That(bend.Axis, Is.EqualTo(Vector2.Zero));
            Assert.That(BendRuns.Violation(samples, bend), Is.Null);
            Assert.That(SpanSweepTests.SweepViolation(samples, bend, 0, 32, out _, out bool shifted), Is.Null);
            Assert.That(shifted, Is.False, "no direction to shift along");
        }
    }
}
