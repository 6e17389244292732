using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>The analytic refinement: the tolerance bounds the landing point along the surface, and the work stays bounded.</summary>
    public class RefinementTests
    {
        static readonly Vector2 k_Down = new Vector2(0f, -9.81f);

        static PredictionSettings Analytic(float dt)
        {
            var s = PredictionSettings.Default;
            s.Model = MotionModel.Analytic;
            s.TimeStep = dt;
            s.MaxSteps = 2000;
            s.MaxTime = 60f;
            return s;
        }

        [TestCase(0.01f)]
        [TestCase(0.05f)]
        [TestCase(0.2f)]
        public void ShallowIncidence_LandingPointWithinToleranceAlongTheGround(float height)
        {
            // A fast horizontal skim: the path meets the ground at a few degrees, where chord error slides the contact far.
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-100f, 0f), new Vector2(100f, 0f));
            var caster = new SegmentTestCaster(world);
            var result = LandingSolver.Predict(new LaunchState(new Vector2(0f, height), new Vector2(20f, 0f), k_Down), Analytic(0.1f), ref caster);
            double x = 20 * Math.Sqrt(2 * height / 9.81);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Point.X, Is.EqualTo(x).Within(1e-4 + 2e-5));
            Assert.That(result.CastCount, Is.LessThanOrEqualTo(PredictionLimits.MaxCasts(result.Step)));
        }

        [Test]
        public void GrazingAlongASurface_SpendsAtMostTheBudget()
        {
            // The apex of the arc skims just under a long ceiling: every refinement span hits conservatively, few exactly.
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-100f, 0f), new Vector2(100f, 0f));
            world.Add(new Vector2(-100f, 1.27421f + 5e-5f), new Vector2(100f, 1.27421f + 5e-5f)); // apex of vy = 5: 25 / 19.62
            var settings = Analytic(0.05f);
            settings.RefinementTolerance = PredictionLimits.MinRefinementTolerance;
            var caster = new SegmentTestCaster(world);
            var result = LandingSolver.Predict(new LaunchState(Vector2.Zero, new Vector2(1f, 5f), k_Down), settings, ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(caster.Casts, Is.EqualTo(result.CastCount));
            Assert.That(result.CastCount, Is.LessThanOrEqualTo(PredictionLimits.MaxCasts(settings.EffectiveSteps)));
        }

        [Test]
        public void RandomScenes_BlockSearchEqualsCastingEveryStep()
        {
            // Seeded: fixed-step block search against a plain loop that casts every physics step itself, over random terrain.
            var random = new Random(20261214);
            int checkedScenes = 0;
            for (int scene = 0; scene < 300; scene++)
            {
                var world = new SegmentTestWorld();
                var points = new Vector2[12];
                float x = -10f;
                for (int i = 0; i < points.Length; i++)
                {
                    points[i] = new Vector2(x, (float)(random.NextDouble() * 4 - 2));
                    x += (float)(random.NextDouble() * 5 + 0.2);
                }
                world.AddChain(points);
                if (random.NextDouble() < 0.5)
                    world.Add(new Vector2((float)(random.NextDouble() * 20 - 5), 3f), new Vector2((float)(random.NextDouble() * 20), 3.5f));
                var launch = new LaunchState(
                    new Vector2((float)(random.NextDouble() * 6 - 3), 2.5f),
                    new Vector2((float)(random.NextDouble() * 16 - 8), (float)(random.NextDouble() * 14 - 2)),
                    k_Down, (float)(random.NextDouble() * 2 + 0.2), (float)(random.NextDouble() < 0.3 ? random.NextDouble() * 2 : 0));
                var settings = PredictionSettings.Default;
                settings.MaxSteps = 400;

                settings.CollisionDetection = scene % 2 == 0 ? CollisionDetection.Continuous : CollisionDetection.Discrete;
                int expectedStep = PerStepLoop.FirstContact(world, launch, settings, out CastHit expected, out _);

                var caster = new SegmentTestCaster(world);
                var result = LandingSolver.Predict(launch, settings, ref caster);
                Assert.That(result.Step, Is.EqualTo(expectedStep), $"scene {scene}");
                if (expectedStep > 0)
                {
                    Assert.That(Vector2.Distance(result.Point, expected.Point), Is.LessThan(1e-4f), $"scene {scene}");
                    checkedScenes++;
                }
            }
            // Discrete scenes (odd ones) mostly pass through the thin chain: a point body ends a step within its 0.01 skin rarely.
            Assert.That(checkedScenes, Is.GreaterThan(100), "most continuous scenes should land");
        }
    }
}
