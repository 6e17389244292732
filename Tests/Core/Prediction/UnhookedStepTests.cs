using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// The search samples hook-free fixed-step paths with <see cref="FixedStepIntegrator.StepUnhooked"/>, a loop on locals;
    /// <see cref="FixedStepIntegrator.Step"/> is the engine's recurrence (checked against Box2D by the conformance suites).
    /// Both must give the same floats, bit for bit, in every regime: damping, terminal speed, rise and fall multipliers,
    /// the translation cap, signed zeros, and paths that leave the world.
    /// </summary>
    public class UnhookedStepTests
    {
        const int k_Seed = 20261218;

        [Test]
        public void StepUnhooked_MatchesStep_BitForBit()
        {
            var random = new Random(k_Seed);
            var positions = new Vector2[41];
            var velocities = new Vector2[41];
            for (int run = 0; run < 3000; run++)
            {
                var settings = PredictionSettings.Default;
                settings.FixedDeltaTime = (float)Math.Pow(10, -3 + 2 * random.NextDouble());
                settings.RiseGravityMultiplier = random.NextDouble() < 0.5 ? 1f : (float)(random.NextDouble() * 3 - 0.5);
                settings.FallGravityMultiplier = random.NextDouble() < 0.5 ? 1f : (float)(random.NextDouble() * 3 - 0.5);
                settings.TerminalSpeed = random.NextDouble() < 0.3 ? (float)(1 + random.NextDouble() * 20) : 0f;
                settings.MaxTranslationSpeed = random.NextDouble() < 0.3 ? (float)(1 + random.NextDouble() * 30) : 1e6f;
                double scale = random.NextDouble() < 0.1 ? 1e7 : 10;
                var position = new Vector2((float)((random.NextDouble() * 2 - 1) * scale), (float)((random.NextDouble() * 2 - 1) * scale));
                var velocity = random.NextDouble() < 0.1 ? new Vector2(-0f, 0f)
                    : new Vector2((float)(random.NextDouble() * 60 - 30), (float)(random.NextDouble() * 60 - 30));
                var gravity = random.NextDouble() < 0.1 ? Vector2.Zero
                    : new Vector2((float)(random.NextDouble() * 20 - 10), (float)(random.NextDouble() * 20 - 10));
                var launch = new LaunchState(position, velocity, gravity, (float)(random.NextDouble() * 2), random.NextDouble() < 0.3 ? (float)random.NextDouble() * 3 : 0f);
                float limit = random.NextDouble() < 0.2 ? Math.Abs(position.X) + Math.Abs(position.Y) + 0.5f : PredictionLimits.MaxCoordinate;

                var reference = new FixedStepIntegrator(launch, settings);
                var fast = new FixedStepIntegrator(launch, settings);
                int count = 1 + random.Next(40);
                int inside = fast.StepUnhooked(positions, velocities, 1, count, limit);
                var hook = new NoExtraAcceleration();
                int expectedInside = count;
                for (int j = 1; j <= count; j++)
                {
                    reference.Step(ref hook);
                    string what = $"seed {k_Seed} run {run} step {j}";
                    Assert.That(Bits(positions[j]), Is.EqualTo(Bits(reference.Position)), what + ": position");
                    Assert.That(Bits(velocities[j]), Is.EqualTo(Bits(reference.Velocity)), what + ": velocity");
                    Vector2 p = reference.Position, v = reference.Velocity;
                    if (!(Math.Abs(p.X) <= limit && Math.Abs(p.Y) <= limit && float.IsFinite(v.X) && float.IsFinite(v.Y)))
                    {
                        expectedInside = j - 1;
                        break;
                    }
                }
                Assert.That(inside, Is.EqualTo(expectedInside), $"seed {k_Seed} run {run}: samples inside the world");
                Assert.That(Bits(fast.Position), Is.EqualTo(Bits(reference.Position)), $"seed {k_Seed} run {run}: final state");
                Assert.That(Bits(fast.Velocity), Is.EqualTo(Bits(reference.Velocity)), $"seed {k_Seed} run {run}: final velocity");
                Assert.That(fast.StepCount, Is.EqualTo(reference.StepCount), $"seed {k_Seed} run {run}: steps taken");
                Assert.That(fast.Clamped, Is.EqualTo(reference.Clamped), $"seed {k_Seed} run {run}: cap reached");
            }
        }

        static (int, int) Bits(Vector2 v) => (BitConverter.SingleToInt32Bits(v.X), BitConverter.SingleToInt32Bits(v.Y));
    }
}
