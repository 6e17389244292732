using NUnit.Framework;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Samples.LandingLegs.Tests
{
    public class LandingLegSettingsTests
    {
        [Test]
        public void Clamped_Default_Unchanged()
        {
            Assert.That(LandingLegSettings.Default.Clamped(), Is.EqualTo(LandingLegSettings.Default));
        }

        [Test]
        public void Clamped_BeyondLimits_TakesTheLimits()
        {
            var settings = new LandingLegSettings
            {
                AnkleHeight = -1f,
                AirExtension = 0f,
                MaxHipDrop = 1e6f,
                MaxReachAngle = 135f,
                TargetHalfLife = 5f,
                ReleaseTime = 0f,
            };

            LandingLegSettings clamped = settings.Clamped();

            Assert.That(clamped.AnkleHeight, Is.EqualTo(0f));
            Assert.That(clamped.AirExtension, Is.EqualTo(LandingLegSettings.MinAirExtension));
            Assert.That(clamped.MaxHipDrop, Is.EqualTo(LandingLegSettings.MaxLength));
            Assert.That(clamped.MaxReachAngle, Is.EqualTo(90f));
            Assert.That(clamped.TargetHalfLife, Is.EqualTo(LandingLegSettings.MaxHalfLife));
            Assert.That(clamped.ReleaseTime, Is.EqualTo(LandingLegSettings.MinReleaseTime));
        }

        [Test]
        public void Clamped_NaN_TakesTheDefault()
        {
            var settings = new LandingLegSettings
            {
                AnkleHeight = float.NaN,
                AirExtension = float.NaN,
                MaxHipDrop = float.NaN,
                MaxReachAngle = float.NaN,
                TargetHalfLife = float.NaN,
                ReleaseTime = float.NaN,
            };

            Assert.That(settings.Clamped(), Is.EqualTo(LandingLegSettings.Default));
        }
    }
}
