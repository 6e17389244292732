using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// A prediction that starts within the contact skin of the ground it jumps from: the first block's conservative cast
    /// hits at once, the first step is cast exactly (the ground being left is ignored) and the rest searched from there.
    /// Truth: Box2D's recurrence in double (<see cref="Reference.Box2DOnFlatGround"/>) from the pose after the first step,
    /// which is out of the skin, one step later.
    /// </summary>
    public class JumpOffTests
    {
        const float k_H = 0.02f;
        const float k_Skin = 0.01f;
        static readonly Vector2 k_Gravity = new Vector2(0f, -9.81f);

        [TestCase(0.0f, 0f, 3f)]
        [TestCase(0.004f, 2f, 5f)]
        [TestCase(0.009f, -3f, 1.5f)]
        [TestCase(0.001f, 6f, 0.9f)]
        public void JumpingOffFromWithinTheSkin_LandsWhereTheRecurrenceSays(float height, float vx, float vy)
        {
            var settings = PredictionSettings.Default;
            settings.FixedDeltaTime = k_H;
            settings.ContactOffset = k_Skin;
            settings.MaxSteps = 2000;
            settings.MaxTime = 60f;
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-1000f, 0f), new Vector2(1000f, 0f));
            var caster = new SegmentTestCaster(world);
            var p0 = new Vector2(0f, height);
            var v0 = new Vector2(vx, vy);

            LandingResult result = LandingSolver.Predict(new LaunchState(p0, v0, k_Gravity), settings, ref caster);

            double v1x = v0.X + k_H * (double)k_Gravity.X, v1y = v0.Y + k_H * (double)k_Gravity.Y;
            var p1 = new Vector2((float)(p0.X + k_H * v1x), (float)(p0.Y + k_H * v1y));
            Assert.That(p1.Y, Is.GreaterThan(k_Skin), "the first step leaves the skin");
            var expected = Reference.Box2DOnFlatGround(p1, new Vector2((float)v1x, (float)v1y), k_Gravity, k_H, 0, k_Skin, 0.0, 2000);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed), "the ground being left is not a contact at the launch");
            Assert.That(result.Step, Is.EqualTo(expected.Step + 1));
            Assert.That(result.Time, Is.EqualTo(expected.Time + k_H).Within(2e-5));
            Assert.That(result.CenterOfMass.X, Is.EqualTo(expected.X).Within(1e-3));
            Assert.That(result.CenterOfMass.Y, Is.EqualTo(expected.Y).Within(1e-4));
        }

        [Test]
        public void MovingIntoTheGroundFromWithinTheSkin_IsStartedInside()
        {
            var settings = PredictionSettings.Default;
            settings.FixedDeltaTime = k_H;
            settings.ContactOffset = k_Skin;
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-1000f, 0f), new Vector2(1000f, 0f));
            var caster = new SegmentTestCaster(world);
            LandingResult result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 0.005f), new Vector2(1f, -1f), k_Gravity), settings, ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.StartedInside), "the first step is still cast on its own");
            Assert.That(result.Step, Is.EqualTo(1));
        }
    }
}
