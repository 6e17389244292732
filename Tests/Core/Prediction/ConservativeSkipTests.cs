using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// The block search skips the part of a conservative span before its hit's fraction. Adversarial scenes put that
    /// fraction as close as geometry allows to a sample's chord parameter: a wall across the path just before a sample, so
    /// the segment ending there is the one that reaches it, with fast, nearly straight flights (long chords, tiny bends)
    /// where the fraction's distance from the sample's parameter is smallest. Skipping that segment would move the contact
    /// to a later step or lose it; the search must equal casting every step.
    /// </summary>
    public class ConservativeSkipTests
    {
        const int k_Seed = 20261218;
        const int k_Scenes = 3000;

        [Test]
        public void WallJustBeforeASample_BlockSearchEqualsCastingEveryStep() => RunScenes(0f);

        /// <summary>
        /// A caster may report a conservative hit up to 10⁻⁴ of the sweep late (<see cref="SweepQuery"/>: an engine's
        /// time-of-impact tolerance, as Box2D's shape cast has); the search keeps that much back before it skips, so such a
        /// caster still gets the answer of casting every step. This caster is late by 0.9·10⁻⁴ on every conservative hit.
        /// </summary>
        [Test]
        public void CasterLateWithinTheTolerance_BlockSearchEqualsCastingEveryStep() => RunScenes(0.9e-4f);

        static void RunScenes(float lateness)
        {
            var random = new Random(k_Seed);
            int landed = 0;
            for (int scene = 0; scene < k_Scenes; scene++)
            {
                double heading = random.NextDouble() * 2 * Math.PI;
                double speed = Math.Pow(10, 1 + 3.5 * random.NextDouble());
                double weak = random.NextDouble() < 0.2 ? 0 : Math.Pow(10, -7 + 6 * random.NextDouble());
                double down = heading + Math.PI / 2 + (random.NextDouble() - 0.5);
                double offset = random.NextDouble() < 0.3 ? Math.Pow(10, 3 + 3 * random.NextDouble()) : 0;
                var launch = new LaunchState(
                    new Vector2((float)(offset + random.NextDouble() * 10), (float)(-offset + random.NextDouble() * 10)),
                    new Vector2((float)(speed * Math.Cos(heading)), (float)(speed * Math.Sin(heading))),
                    new Vector2((float)(weak * Math.Cos(down)), (float)(weak * Math.Sin(down))));
                var settings = PredictionSettings.Default;
                settings.FixedDeltaTime = (float)(0.002 + random.NextDouble() * 0.03);
                settings.MaxSteps = 200;
                settings.MaxTime = 600f;
                settings.MaxTranslationSpeed = 1e6f;
                double skin = random.NextDouble();
                settings.ContactOffset = skin < 0.4 ? 0f : skin < 0.7 ? 0.01f : (float)(random.NextDouble() * 0.1);
                settings.CollisionDetection = random.NextDouble() < 0.5 ? CollisionDetection.Continuous : CollisionDetection.Discrete;

                // The samples, to aim the wall: sample k of the engine's recurrence.
                var integrator = new FixedStepIntegrator(launch, settings);
                var hook = new NoExtraAcceleration();
                // Sample 2 is the middle of the first conservative span of two segments (the earliest span the halving of
                // the first block reaches), where the slack between a hit's fraction and the sample's parameter is smallest.
                int target = random.NextDouble() < 0.4 ? 2 : 2 + random.Next(150);
                Vector2 before = default, at = default;
                for (int k = 1; k <= target; k++)
                {
                    before = integrator.Position;
                    integrator.Step(ref hook);
                    at = integrator.Position;
                }
                // A wall across the segment ending at sample `target`, through it or a hair before (up to 10⁻⁷ of the segment, and up to the skin), to float rounding.
                Vector2 segment = at - before;
                double length = segment.Length();
                Vector2 along = segment / (float)length;
                var across = new Vector2(-along.Y, along.X);
                float back = (random.NextDouble() < 0.5 ? 0f : (float)(random.NextDouble() * 1e-7 * length))
                    + (random.NextDouble() < 0.5 ? 0f : settings.ContactOffset * (float)random.NextDouble());
                Vector2 centre = at - back * along;
                float half = (float)(0.5 + random.NextDouble() * length);
                var world = new SegmentTestWorld();
                world.Add(centre - half * across, centre + half * across);

                int expectedStep = PerStepLoop.FirstContact(world, launch, settings, out CastHit expected, out _);
                var caster = new LateConservativeCaster(new SegmentTestCaster(world), lateness);
                LandingResult result = LandingSolver.Predict(launch, settings, ref caster);
                Assert.That(result.Step, Is.EqualTo(expectedStep), $"seed {k_Seed} scene {scene}: contact step (wall before sample {target}, lateness {lateness})");
                if (expectedStep > 0)
                {
                    landed++;
                    Assert.That(Vector2.Distance(result.Point, expected.Point), Is.LessThanOrEqualTo(1e-6f * (1 + expected.Point.Length())),
                        $"seed {k_Seed} scene {scene}: contact point");
                }
            }
            Assert.That(landed, Is.GreaterThan(k_Scenes / 2), "most walls are reached");
        }

        /// <summary>Reports every conservative hit <c>lateness</c> of the sweep later than the inner caster (at most 1).</summary>
        struct LateConservativeCaster : ISegmentCaster
        {
            SegmentTestCaster m_Inner;
            readonly float m_Lateness;

            public LateConservativeCaster(SegmentTestCaster inner, float lateness)
            {
                m_Inner = inner;
                m_Lateness = lateness;
            }

            public bool SupportsProbe => m_Inner.SupportsProbe;

            public bool Cast(in SweepQuery query, out CastHit hit)
            {
                if (!m_Inner.Cast(query, out hit))
                    return false;
                if (query.Conservative && m_Lateness > 0f)
                {
                    float fraction = Math.Min(1f, hit.Fraction + m_Lateness);
                    hit = new CastHit(hit.Point, hit.Normal, Vector2.Lerp(query.Start, query.End, fraction), fraction, hit.SurfaceId, hit.StartedInside && fraction == 0f);
                }
                return true;
            }
        }
    }
}
