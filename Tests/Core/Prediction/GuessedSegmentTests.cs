using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// The block search with its guesses (a conservative hit's plane names the segment where the contact is expected,
    /// which in continuous mode asks the time-of-impact question before the skin one, <see cref="EngineContact.ResolveExpected"/>)
    /// must give exactly what casting every step gives. Two references per seeded scene: the same solver over a caster that
    /// clears nothing conservatively (every conservative sweep "hits" at its start, so the search halves down to single
    /// steps, each cast with the skin and then resolved by the engine's rule): equal bit for bit; and the independent
    /// per-step loop (<see cref="PerStepLoop"/>, the engine's rule written from Box2D's step order): the same step, the
    /// body where the loop stops it to the TOI back-off's tangent error. Scenes: flat and polyline ground, one- and
    /// two-sided, boxes and circles on it; point, circle, box and capsule probes; gravity tilted up to 30°; damping and
    /// multipliers in some (measured bends).
    /// </summary>
    public class GuessedSegmentTests
    {
        const int k_Seed = 20261222;
        const int k_Scenes = 800;

        /// <summary>Counts exact casts that ask the TOI question of a segment before (without) its skin cast.</summary>
        sealed class RecordingCaster : ISegmentCaster
        {
            ReferenceCaster m_Inner;
            readonly float m_Skin;
            SweepQuery m_Last;
            bool m_HasLast;
            public int TimeOfImpactFirst, TimeOfImpactFirstHits;

            public RecordingCaster(ReferenceCaster inner, float skin)
            {
                m_Inner = inner;
                m_Skin = skin;
            }

            public bool SupportsProbe => m_Inner.SupportsProbe;

            public bool Cast(in SweepQuery query, out CastHit hit)
            {
                bool any = m_Inner.Cast(query, out hit);
                if (query.Conservative)
                    return any;
                bool afterSkin = m_HasLast && m_Last.Start == query.Start && m_Last.End == query.End && m_Last.Inflation == m_Skin;
                if (query.Inflation < m_Skin && query.Start != query.End && !afterSkin)
                {
                    TimeOfImpactFirst++;
                    if (any && !hit.StartedInside)
                        TimeOfImpactFirstHits++;
                }
                m_Last = query;
                m_HasLast = true;
                return any;
            }
        }

        /// <summary>Answers every conservative sweep with a hit at its start, so the search proves nothing clear and casts every step.</summary>
        struct BlindCaster : ISegmentCaster
        {
            ReferenceCaster m_Inner;

            public BlindCaster(ReferenceCaster inner) => m_Inner = inner;

            public bool SupportsProbe => m_Inner.SupportsProbe;

            public bool Cast(in SweepQuery query, out CastHit hit)
            {
                if (!query.Conservative)
                    return m_Inner.Cast(query, out hit);
                hit = new CastHit(query.Start, Vector2.UnitY, query.Start, 0f, 0, false);
                return true;
            }
        }

        static float Uniform(Random random, double lo, double hi) => (float)(lo + (hi - lo) * random.NextDouble());

        static ReferenceWorld MakeWorld(Random random, int kind, out string name)
        {
            var world = new ReferenceWorld();
            bool twoSided = random.NextDouble() < 0.5;
            name = (twoSided ? "two-sided " : "one-sided ") + (kind == 1 ? "polyline" : kind == 2 ? "ground with boxes and circles" : "flat ground");
            if (kind == 1)
            {
                var points = new Vector2[40];
                float x = -80f;
                for (int i = 0; i < points.Length; i++)
                {
                    points[i] = new Vector2(x, Uniform(random, -2, 2));
                    x += Uniform(random, 0.3, 6);
                }
                world.AddEdgeChain(points, twoSided);
                return world;
            }
            world.AddEdgeChain(new[] { new Vector2(-500f, 0f), new Vector2(500f, 0f) }, twoSided);
            if (kind == 2)
            {
                for (int i = 0; i < 10; i++)
                    world.AddBox(new Vector2(Uniform(random, -30, 30), Uniform(random, 0, 2)), new Vector2(Uniform(random, 0.3, 3), Uniform(random, 0.3, 3)),
                        Uniform(random, 0, 90));
                for (int i = 0; i < 6; i++)
                    world.AddCircle(new Vector2(Uniform(random, -30, 30), Uniform(random, 0, 2)), Uniform(random, 0.2, 2));
            }
            return world;
        }

        static ProbeShape MakeProbe(Random random, out string name)
        {
            int kind = random.Next(4);
            float width = Uniform(random, 0.2, 1.0);
            name = new[] { "point", "circle", "box", "capsule" }[kind];
            return kind == 0 ? ProbeShape.Point
                : kind == 1 ? ProbeShape.Circle(0.5f * width)
                : kind == 2 ? ProbeShape.Box(new Vector2(width, Uniform(random, 0.2, 1.5)))
                : ProbeShape.Capsule(new Vector2(width, width + Uniform(random, 0, 1)));
        }

        [Test]
        public void RandomScenes_BlockSearchWithGuesses_EqualsCastingEveryStep_BitForBit()
        {
            var random = new Random(k_Seed);
            int landed = 0, continuous = 0, toiFirst = 0, toiFirstHits = 0, toiContacts = 0;
            float farthest = 0f;
            for (int scene = 0; scene < k_Scenes; scene++)
            {
                ReferenceWorld world = MakeWorld(random, scene % 3, out string worldName);
                ProbeShape probe = MakeProbe(random, out string probeName);
                double angle = (-90 + 60 * (random.NextDouble() - 0.5)) * Math.PI / 180;
                var gravity = new Vector2((float)(9.81 * Math.Cos(angle)), (float)(9.81 * Math.Sin(angle)));
                var settings = PredictionSettings.Default;
                settings.FixedDeltaTime = random.NextDouble() < 0.5 ? 0.02f : Uniform(random, 0.005, 0.03);
                settings.ContactOffset = random.NextDouble() < 0.6 ? 0.01f : Uniform(random, 0.005, 0.08);
                settings.CollisionDetection = random.NextDouble() < 0.85 ? CollisionDetection.Continuous : CollisionDetection.Discrete;
                settings.MaxSteps = 600;
                settings.MaxTime = 20f;
                if (random.NextDouble() < 0.2)
                {
                    settings.RiseGravityMultiplier = Uniform(random, 0.5, 2);
                    settings.FallGravityMultiplier = Uniform(random, 1, 3);
                }
                float damping = random.NextDouble() < 0.2 ? Uniform(random, 0, 1) : 0f;
                var launch = new LaunchState(new Vector2(Uniform(random, -10, 10), Uniform(random, 3, 8)),
                    new Vector2(Uniform(random, -10, 10), Uniform(random, -3, 10)), gravity, 1f, damping);
                string where = $"seed {k_Seed} scene {scene}: {worldName}, {probeName} probe, {settings.CollisionDetection}, skin {settings.ContactOffset:R}, "
                    + $"h {settings.FixedDeltaTime:R}, launch {launch.Position} {launch.Velocity}, gravity {gravity}, damping {damping:R}";

                var recorder = new RecordingCaster(new ReferenceCaster(world, probe), settings.ContactOffset);
                LandingResult result = LandingSolver.Predict(launch, settings, ref recorder);
                var blind = new BlindCaster(new ReferenceCaster(world, probe));
                LandingResult every = LandingSolver.Predict(launch, settings, ref blind);
                var perStep = new ReferenceCaster(world, probe);
                int expectedStep = PerStepLoop.FirstContact(ref perStep, launch, settings, out CastHit expected, out _);

                Assert.That(result.Status, Is.EqualTo(every.Status), $"{where}: status");
                Assert.That(result.Step, Is.EqualTo(every.Step), $"{where}: step");
                Assert.That(result.Time, Is.EqualTo(every.Time), $"{where}: time");
                Assert.That(result.Point, Is.EqualTo(every.Point), $"{where}: point");
                Assert.That(result.CenterOfMass, Is.EqualTo(every.CenterOfMass), $"{where}: centre of mass");
                Assert.That(result.Normal, Is.EqualTo(every.Normal), $"{where}: normal");
                Assert.That(result.SurfaceId, Is.EqualTo(every.SurfaceId), $"{where}: surface id");
                Assert.That(result.Surface, Is.EqualTo(every.Surface), $"{where}: surface kind");
                Assert.That(result.ImpactVelocity, Is.EqualTo(every.ImpactVelocity), $"{where}: impact velocity");
                Assert.That(result.Step, Is.EqualTo(expectedStep), $"{where}: the per-step loop's step");
                if (expectedStep > 0)
                {
                    landed++;
                    // The loop stops a TOI contact with a cast at separation T; the search backs off along the tangent of the
                    // separation from the TOI cast (exact against flat faces): the two differ at corners and curves, by less than
                    // the TOI tolerance slop/4 (2·10⁻⁴ at most in these scenes).
                    float apart = Vector2.Distance(result.CenterOfMass, expected.CenterOfMass);
                    farthest = Math.Max(farthest, apart);
                    Assert.That(apart, Is.LessThan((float)(Reference.LinearSlop / 4)), $"{where}: the per-step loop's centre of mass");
                }
                if (settings.CollisionDetection == CollisionDetection.Continuous)
                {
                    continuous++;
                    toiFirst += recorder.TimeOfImpactFirst;
                    toiFirstHits += recorder.TimeOfImpactFirstHits;
                    if (recorder.TimeOfImpactFirstHits > 0)
                        toiContacts++;
                }
            }
            TestContext.WriteLine($"{landed} landed of {k_Scenes}; {continuous} continuous; TOI asked first {toiFirst} times, {toiFirstHits} hits, in {toiContacts} scenes; farthest from the loop's centre {farthest:G3}");
            Assert.That(landed, Is.GreaterThan(k_Scenes * 3 / 4), $"seed {k_Seed}: scenes that land");
            Assert.That(toiContacts, Is.GreaterThan(continuous / 2), $"seed {k_Seed}: continuous scenes whose contact the guessed segment's TOI cast found");
            Assert.That(toiFirst, Is.GreaterThan(toiFirstHits), $"seed {k_Seed}: guessed segments that were clear too (the skin cast after the TOI one)");
        }
    }
}
