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
                double speed = Math.Pow(10, -3 + 6 * random.NextDouble());
                double heading = random.NextDouble() * 2 * Math.PI;
                var velocity = new Vector2((float)(speed * Math.Cos(heading)), (float)(speed * Math.Sin(heading)));
                double gravity = Math.Pow(10, -4 + 6 * random.NextDouble());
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

                double bound = body.PlainBend(samples[0], startVelocity, body.Velocity, steps);
                double worst = 0;
                for (int k = 1; k < steps; k++)
                {
                    double dx = ((double)samples[k + 1].X - samples[k].X) - ((double)samples[k].X - samples[k - 1].X);
                    double dy = ((double)samples[k + 1].Y - samples[k].Y) - ((double)samples[k].Y - samples[k - 1].Y);
                    worst = Math.Max(worst, Math.Sqrt(dx * dx + dy * dy));
                }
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
    }
}
