using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>The optional path written into a caller-owned buffer.</summary>
    public class PathOutputTests
    {
        static readonly Vector2 k_Down = new Vector2(0f, -9.81f);

        [Test]
        public void FixedStep_Path_IsLaunchThenStepPositionsThenLanding()
        {
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-100f, 0f), new Vector2(100f, 0f));
            var caster = new SegmentTestCaster(world);
            var launch = new LaunchState(new Vector2(0f, 2f), new Vector2(1f, 0f), k_Down);
            Span<Vector2> path = stackalloc Vector2[256];
            var result = LandingSolver.Predict(launch, PredictionSettings.Default, ref caster, path, out int count, out bool truncated);

            Assert.That(truncated, Is.False);
            Assert.That(count, Is.EqualTo(result.Step + 1));
            Assert.That(path[0], Is.EqualTo(launch.Position));
            Assert.That(path[count - 1], Is.EqualTo(result.CenterOfMass));
            // Independent recurrence for the intermediate points (no damping): y_n = 2 − g·h²·n(n+1)/2.
            for (int n = 1; n < count - 1; n++)
                Assert.That(path[n].Y, Is.EqualTo(2 - 9.81 * 0.02 * 0.02 * n * (n + 1) / 2).Within(1e-4));
        }

        [Test]
        public void SmallBuffer_IsFilledAndFlaggedTruncated()
        {
            var caster = new SegmentTestCaster(new SegmentTestWorld());
            var settings = PredictionSettings.Default;
            settings.MaxSteps = 40;
            Span<Vector2> path = stackalloc Vector2[8];
            var result = LandingSolver.Predict(new LaunchState(Vector2.Zero, Vector2.One, k_Down), settings, ref caster, path, out int count, out bool truncated);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.NoLanding));
            Assert.That(count, Is.EqualTo(8));
            Assert.That(truncated, Is.True);
        }

        [Test]
        public void NoLanding_PathHoldsEverySearchedStep()
        {
            var caster = new SegmentTestCaster(new SegmentTestWorld());
            var settings = PredictionSettings.Default;
            settings.MaxSteps = 37;
            Span<Vector2> path = stackalloc Vector2[64];
            LandingSolver.Predict(new LaunchState(Vector2.Zero, Vector2.One, k_Down), settings, ref caster, path, out int count, out bool truncated);
            Assert.That(count, Is.EqualTo(38));
            Assert.That(truncated, Is.False);
        }
    }
}
