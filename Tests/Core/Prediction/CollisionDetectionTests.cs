using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// When the engine registers a fixed-step contact in each collision detection mode, on straight constant-speed drops whose
    /// poses are known in closed form (how-it-works.md: collide at the pose a step left, TOI within the step in continuous mode;
    /// TOI target T = max(0.005, skin − 0.015) = 0.005 and decision distance T − 0.00125 for the 0.01 skin).
    /// </summary>
    public class CollisionDetectionTests
    {
        const float k_H = 0.02f;

        static PredictionSettings Settings(CollisionDetection mode)
        {
            var s = PredictionSettings.Default;
            s.FixedDeltaTime = k_H;
            s.CollisionDetection = mode;
            return s;
        }

        static LandingResult DropOntoFlatGround(float startHeight, CollisionDetection mode)
        {
            // No gravity, 1 m/s down: pose n is at startHeight − 0.02·n exactly enough for millimetre margins.
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-10f, 0f), new Vector2(10f, 0f));
            var caster = new SegmentTestCaster(world);
            return LandingSolver.Predict(new LaunchState(new Vector2(0f, startHeight), new Vector2(0f, -1f), Vector2.Zero), Settings(mode), ref caster);
        }

        [TestCase(CollisionDetection.Continuous)]
        [TestCase(CollisionDetection.Discrete)]
        public void StepEndsInsideSkinAboveToiStop_RegisteredNextStepAtThatPose(CollisionDetection mode)
        {
            // Step 5 ends at 0.008: within the 0.01 skin, above the TOI decision distance 0.00375, so no TOI event; the
            // collide phase of step 6 sees that pose.
            LandingResult r = DropOntoFlatGround(0.108f, mode);
            Assert.That(r.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(r.Step, Is.EqualTo(6));
            Assert.That(r.Time, Is.EqualTo(5 * k_H).Within(1e-6));
            Assert.That(r.CenterOfMass.Y, Is.EqualTo(0.008f).Within(1e-5f));
        }

        [Test]
        public void Continuous_StepEndsBelowToiDecision_RegisteredInThatStepAtTheToiStop()
        {
            // Step 5 ends at 0.003 < 0.00375: the TOI phase of step 5 stops the body at 0.005, 0.018 into the 0.02 step.
            LandingResult r = DropOntoFlatGround(0.103f, CollisionDetection.Continuous);
            Assert.That(r.Step, Is.EqualTo(5));
            Assert.That(r.Time, Is.EqualTo((4 + 0.018 / 0.02) * k_H).Within(1e-6));
            Assert.That(r.CenterOfMass.Y, Is.EqualTo(0.005f).Within(1e-5f));
        }

        [Test]
        public void Discrete_StepEndsBelowToiDecision_StillRegisteredNextStep()
        {
            LandingResult r = DropOntoFlatGround(0.103f, CollisionDetection.Discrete);
            Assert.That(r.Step, Is.EqualTo(6));
            Assert.That(r.Time, Is.EqualTo(5 * k_H).Within(1e-6));
            Assert.That(r.CenterOfMass.Y, Is.EqualTo(0.003f).Within(1e-5f));
        }

        [TestCase(CollisionDetection.Continuous, 1, 4)]
        [TestCase(CollisionDetection.Discrete, 2, 21)]
        public void FastBodyOverThinEdge_DiscretePassesThroughToTheGround(CollisionDetection mode, int surface, int step)
        {
            // 0.5 m per step from y = 2.25: pose n at 2.25 − 0.5·n. No pose lies within the 0.01 skin of the edge at y = 0.5
            // (pose 3 is 0.25 above it, pose 4 0.25 below), so only a sweep sees it; pose 20 (−7.75) is 0.005 above the ground.
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-10f, 0.5f), new Vector2(10f, 0.5f));  // surface 1: a thin two-sided edge
            world.Add(new Vector2(-10f, -7.755f), new Vector2(10f, -7.755f)); // surface 2: the ground
            var caster = new SegmentTestCaster(world);
            LandingResult r = LandingSolver.Predict(new LaunchState(new Vector2(0f, 2.25f), new Vector2(0f, -25f), Vector2.Zero), Settings(mode), ref caster);
            // Continuous: the sweep of step 4 (0.75 → 0.25) crosses the edge, so its TOI phase registers it. Discrete: the
            // body passes through and the collide phase of step 21 registers pose 20 on the ground.
            Assert.That(r.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(r.SurfaceId, Is.EqualTo(surface));
            Assert.That(r.Step, Is.EqualTo(step));
        }

        [TestCase(CollisionDetection.Continuous)]
        [TestCase(CollisionDetection.Discrete)]
        public void ManyPredictions_AllocateNothing(CollisionDetection mode)
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-50f, 0f), new Vector2(0f, -1f), new Vector2(50f, 2f) });
            world.AddBox(new Vector2(3f, 3f), new Vector2(2f, 0.2f), 10f);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.3f));
            PredictionSettings settings = Settings(mode);
            Predictions(settings, ref caster); // every path the launches take runs once (and is compiled) before measuring

            long before = GC.GetAllocatedBytesForCurrentThread();
            int landed = Predictions(settings, ref caster);
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

            Assert.That(landed, Is.EqualTo(500));
            Assert.That(allocated, Is.EqualTo(0L));
        }

        static int Predictions(in PredictionSettings settings, ref ReferenceCaster caster)
        {
            int landed = 0;
            for (int i = 0; i < 500; i++)
            {
                var launch = new LaunchState(new Vector2(-5f + 0.02f * i, 5f), new Vector2(3f - 0.012f * i, 4f), new Vector2(0f, -9.81f));
                landed += LandingSolver.Predict(launch, settings, ref caster).HasLanded ? 1 : 0;
            }
            return landed;
        }
    }
}
