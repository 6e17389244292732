using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// Flights on the edge of the block search's bounds: an arc whose apex sample reaches a ceiling at exactly the contact
    /// skin. The segment into the apex touches at its very end and the next one leaves, so whether the engine registers
    /// the ceiling is decided by rounding, and a block's conservative chord touches it within rounding of its inflation.
    /// The block search must still give the step the plain loop gives that casts every physics step itself (PerStepLoop),
    /// over the test's own double-precision caster. (The margins themselves are held by InflationMarginTests and
    /// ConservativeSkipTests, which fail without them.)
    /// </summary>
    public class ApexAtSkinTests
    {
        const int k_Flights = 3000;
        const int k_Seed = 20261218;

        [Test]
        public void ApexAtExactlyTheSkinUnderACeiling_BlockSearchEqualsCastingEveryStep()
        {
            var random = new Random(k_Seed);
            int touched = 0;
            for (int flight = 0; flight < k_Flights; flight++)
            {
                var settings = PredictionSettings.Default;
                settings.MaxSteps = 300;
                settings.CollisionDetection = flight % 2 == 0 ? CollisionDetection.Continuous : CollisionDetection.Discrete;
                float gravity = -(float)(5 + random.NextDouble() * 20);
                var launch = new LaunchState(
                    new Vector2((float)(random.NextDouble() * 200 - 100), (float)(random.NextDouble() * 20 - 10)),
                    new Vector2((float)(random.NextDouble() * 20 - 10), (float)(2 + random.NextDouble() * 12)),
                    new Vector2((float)(random.NextDouble() - 0.5), gravity));

                // The apex sample of the engine's recurrence, found by stepping it here.
                var body = new FixedStepIntegrator(launch, settings);
                var hook = new NoExtraAcceleration();
                Vector2 apex = body.Position;
                for (int i = 0; i < settings.MaxSteps; i++)
                {
                    body.Step(ref hook);
                    if (body.Position.Y > apex.Y)
                        apex = body.Position;
                }

                var world = new SegmentTestWorld();
                float ceiling = apex.Y + settings.ContactOffset;
                world.Add(new Vector2(apex.X - 50f, ceiling), new Vector2(apex.X + 50f, ceiling));
                world.Add(new Vector2(apex.X - 200f, launch.Position.Y - 40f), new Vector2(apex.X + 200f, launch.Position.Y - 40f));

                int expected = PerStepLoop.FirstContact(world, launch, settings, out CastHit truth, out _);
                var caster = new SegmentTestCaster(world);
                LandingResult result = LandingSolver.Predict(launch, settings, ref caster);
                Assert.That(result.Step, Is.EqualTo(expected), $"seed {k_Seed}, flight {flight}");
                if (expected > 0 && truth.Point.Y > launch.Position.Y - 20f)
                    touched++;
            }
            Assert.That(touched, Is.GreaterThan(k_Flights / 10), "the ceiling should register in a good share of the flights");
        }
    }
}
