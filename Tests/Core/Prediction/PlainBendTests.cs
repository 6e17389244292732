using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// <see cref="FixedStepIntegrator.PlainBend"/> bounds the second differences of the float samples from the recurrence
    /// alone. Truth here: the samples the integrator really produces, their second differences computed in double (exact for
    /// differences of floats), over seeded runs of plain steps (no damping, no terminal speed, no cap reached, no hook) with
    /// any gravity, rise and fall multipliers, steps from 10⁻⁴ s, coordinates up to 10⁶ and speeds up to 10³.
    /// </summary>
    public class PlainBendTests
    {
        const int k_Seed = 20261218;
        const int k_Runs = 4000;

        [Test]
        public void PlainBend_BoundsEverySecondDifferenceOfTheFloatSamples()
        {
            var random = new Random(k_Seed);
            int checkedRuns = 0;
            double tightest = double.PositiveInfinity;
            for (int run = 0; run < k_Runs; run++)
            {
                double scale = Math.Pow(10, -1 + 7 * random.NextDouble());
                var position = new Vector2((float)((random.NextDouble() * 2 - 1) * scale), (float)((random.NextDouble() * 2 - 1) * scale));
                double speed = random.NextDouble() < 0.05 ? 0 : Math.Pow(10, -3 + 6 * random.NextDouble());
                double heading = random.NextDouble() * 2 * Math.PI;
                var velocity = new Vector2((float)(speed * Math.Cos(heading)), (float)(speed * Math.Sin(heading)));
                double gravity = random.NextDouble() < 0.05 ? 0 : Math.Pow(10, -4 + 6 * random.NextDouble());
                double angle = random.NextDouble() * 2 * Math.PI;
                var g = new Vector2((float)(gravity * Math.Cos(angle)), (float)(gravity * Math.Sin(angle)));
                var settings = PredictionSettings.Default;
                settings.FixedDeltaTime = (float)Math.Pow(10, -4 + 3 * random.NextDouble());
                settings.RiseGravityMultiplier = (float)(random.NextDouble() * 4);
                settings.FallGravityMultiplier = (float)(random.NextDouble() * 4);
                settings.MaxTranslationSpeed = 1e30f;
                var launch = new LaunchState(position, velocity, g, (float)(random.NextDouble() * 3), 0f);
                var body = new FixedStepIntegrator(launch, settings);
                Assert.That(body.HasPlainRecurrence, Is.True, $"seed {k_Seed} run {run}: no damping, no terminal speed");

                int steps = 2 + random.Next(40);
                var samples = new Vector2[steps + 1];
                samples[0] = body.Position;
                Vector2 startVelocity = body.Velocity;
                var hook = new NoExtraAcceleration();
                for (int k = 1; k <= steps; k++)
                {
                    body.Step(ref hook);
                    samples[k] = body.Position;
                }
                Assert.That(body.Clamped, Is.False);

                double bound = body.PlainBend(samples[0], startVelocity, body.Velocity, steps).Size;
                double worst = LargestSecondDifference(samples);
                Assert.That(bound, Is.GreaterThanOrEqualTo(worst), $"seed {k_Seed} run {run}: steps {steps}, h {settings.FixedDeltaTime:R}, start {position}, velocity {velocity}, gravity {g}");
                if (worst > 0)
                    tightest = Math.Min(tightest, bound / worst);
                checkedRuns++;
            }
            Assert.That(checkedRuns, Is.EqualTo(k_Runs));
            // Where positions round little against h²·|g| the bound is close to the truth (it is a bound, not a guess).
            Assert.That(tightest, Is.LessThan(1.01), $"seed {k_Seed}: the tightest bound / true second difference");
        }

        [Test]
        public void BlockBend_AcrossBlocks_BoundsEachBlock_AndMeasuresBlocksWhereTheCapActs()
        {
            // The sampler over blocks of several sizes (the search uses 32 steps, shorter at the window's end), each block's sample 0 the last one's end,
            // the start velocity carried over and the cap flag cleared per block. The cap (12 m/s) is first reached about
            // 1.5 s in: the block where a step is scaled to it is measured from its samples, every other block takes the
            // closed form, which is then within a percent of the truth at these coordinates.
            var settings = PredictionSettings.Default;
            settings.MaxTranslationSpeed = 12f;
            var launch = new LaunchState(new Vector2(3f, 40f), new Vector2(2f, 3f), new Vector2(0f, -9.81f));
            var sampler = new FixedStepSampler<NoExtraAcceleration>(launch, settings, default);
            var positions = new Vector2[33];
            var velocities = new Vector2[33];
            positions[0] = sampler.Start;
            int[] sizes = { 4, 16, 32, 32, 32 };
            int cappedBlocks = 0, closedFormBlocks = 0;
            foreach (int n in sizes)
            {
                Assert.That(sampler.Fill(1, n, positions, velocities), Is.EqualTo(n));
                var block = new ReadOnlySpan<Vector2>(positions, 0, n + 1);
                double bound = sampler.BlockBend(block).Size;
                double worst = LargestSecondDifference(block);
                Assert.That(bound, Is.GreaterThanOrEqualTo(worst), $"block of {n}");
                if (velocities[n].Length() >= 12f * (1 - 1e-6f))
                {
                    // at the cap: every step of this block past the first capped one is scaled, so it is measured
                    Assert.That(bound, Is.EqualTo(BlockSearch.LargestBend(block)), $"block of {n} reaching the cap: measured");
                    cappedBlocks++;
                }
                else
                {
                    Assert.That(bound, Is.LessThan(worst * 1.01 + 1e-9), $"block of {n}: the closed form, tight");
                    closedFormBlocks++;
                }
                positions[0] = positions[n];
            }
            Assert.That(cappedBlocks, Is.GreaterThan(0), "the flight reaches the cap");
            Assert.That(closedFormBlocks, Is.GreaterThan(0));
        }

        [Test]
        public void LargestBend_OnFloatExactParabolas_IsTight()
        {
            // Power-of-two step and gravity, integer start, quarter-unit velocities: the samples carry no rounding, so the
            // measured bound must exceed the true second difference only by its rounding slack (under 10⁻⁴ of it).
            var random = new Random(k_Seed);
            var settings = PredictionSettings.Default;
            settings.FixedDeltaTime = 1f / 64;
            for (int run = 0; run < 200; run++)
            {
                var launch = new LaunchState(new Vector2(random.Next(-8, 8), random.Next(-8, 8)),
                    new Vector2(random.Next(-40, 40) / 4f, random.Next(-40, 40) / 4f), new Vector2(0f, -8f));
                var body = new FixedStepIntegrator(launch, settings);
                var hook = new NoExtraAcceleration();
                var samples = new Vector2[33];
                samples[0] = body.Position;
                for (int k = 1; k <= 32; k++)
                {
                    body.Step(ref hook);
                    samples[k] = body.Position;
                }
                double truth = 8.0 / 64 / 64; // h²·|g|, exact for these samples
                double measured = BlockSearch.LargestBend(samples);
                Assert.That(measured, Is.GreaterThanOrEqualTo(truth), $"seed {k_Seed} run {run}");
                Assert.That((measured - truth) / truth, Is.LessThan(1e-4), $"seed {k_Seed} run {run}: slack of the measured bend");
            }
        }

        [Test]
        public void ReachingTheCap_IsReported_SoTheBendIsMeasuredInstead()
        {
            var settings = PredictionSettings.Default;
            settings.MaxTranslationSpeed = 5f;
            var body = new FixedStepIntegrator(new LaunchState(Vector2.Zero, new Vector2(4.9f, 0f), new Vector2(0f, -9.81f)), settings);
            var hook = new NoExtraAcceleration();
            body.Step(ref hook);
            Assert.That(body.Clamped, Is.False, "4.9 m/s plus one step of gravity stays under 5 m/s");
            for (int k = 0; k < 10; k++)
                body.Step(ref hook);
            Assert.That(body.Clamped, Is.True);
            Assert.That(body.Velocity.Length(), Is.EqualTo(5f).Within(1e-5f));
        }

        [Test]
        public void Damping_TerminalSpeed_OrAMultiplierAgainstGravity_AreNotPlain()
        {
            var launch = new LaunchState(Vector2.Zero, Vector2.One, new Vector2(0f, -9.81f), 1f, 0.5f);
            Assert.That(new FixedStepIntegrator(launch, PredictionSettings.Default).HasPlainRecurrence, Is.False, "damping");
            var undamped = new LaunchState(Vector2.Zero, Vector2.One, new Vector2(0f, -9.81f));
            var terminal = PredictionSettings.Default;
            terminal.TerminalSpeed = 20f;
            Assert.That(new FixedStepIntegrator(undamped, terminal).HasPlainRecurrence, Is.False, "terminal speed");
            var against = PredictionSettings.Default;
            against.FallGravityMultiplier = -1f;
            Assert.That(new FixedStepIntegrator(undamped, against).HasPlainRecurrence, Is.False, "fall multiplier against gravity");
            Assert.That(new FixedStepIntegrator(undamped, PredictionSettings.Default).HasPlainRecurrence, Is.True);
        }

        /// <summary>max |x_{k+1} − 2·x_k + x_{k−1}| of float samples, in double (differences of floats are exact there).</summary>
        static double LargestSecondDifference(ReadOnlySpan<Vector2> samples)
        {
            double worst = 0;
            for (int k = 1; k + 1 < samples.Length; k++)
            {
                double dx = ((double)samples[k + 1].X - samples[k].X) - ((double)samples[k].X - samples[k - 1].X);
                double dy = ((double)samples[k + 1].Y - samples[k].Y) - ((double)samples[k].Y - samples[k - 1].Y);
                worst = Math.Max(worst, Math.Sqrt(dx * dx + dy * dy));
            }
            return worst;
        }
    }
}
