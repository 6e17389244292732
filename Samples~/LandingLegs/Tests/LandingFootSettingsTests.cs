using NUnit.Framework;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Samples.LandingLegs.Tests
{
    public class LandingFootSettingsTests
    {
        [Test]
        public void Validate_Default_NoProblem()
        {
            Assert.That(LandingFootSettings.Default.Validate(), Is.EqualTo(FootSettingsProblem.None));
        }

        static TestCaseData Bad(string field, float value, FootSettingsProblem expected) =>
            new TestCaseData(field, value, expected).SetName($"Validate_{field}Is{Describe(value)}_Reports{expected}");

        static string Describe(float value) =>
            float.IsNaN(value) ? "NaN" : value < 0f ? "Negative" : float.IsInfinity(value) ? "Infinite" : "OutOfRange";

        static readonly TestCaseData[] s_BadFields =
        {
            Bad("StanceWidth", -0.1f, FootSettingsProblem.StanceWidth),
            Bad("StanceWidth", float.NaN, FootSettingsProblem.StanceWidth),
            Bad("ProbeHeight", FootPlacementLimits.MaxProbeLength * 2f, FootSettingsProblem.ProbeHeight),
            Bad("ProbeDepth", float.NaN, FootSettingsProblem.ProbeDepth),
            Bad("ProbeAxis", 7f, FootSettingsProblem.ProbeAxis),
            Bad("LeadTime", 0f, FootSettingsProblem.LeadTime),
            Bad("LeadTime", float.PositiveInfinity, FootSettingsProblem.LeadTime),
            Bad("CrouchPerSpeed", -1f, FootSettingsProblem.CrouchPerSpeed),
            Bad("MaxCrouchDepth", float.NaN, FootSettingsProblem.MaxCrouchDepth),
            Bad("RecoveryTime", FootPlacementLimits.MaxRecoveryTime + 1f, FootSettingsProblem.RecoveryTime),
        };

        [TestCaseSource(nameof(s_BadFields))]
        public void Validate_BadField_ReportsThatField(string field, float value, FootSettingsProblem expected)
        {
            LandingFootSettings settings = LandingFootSettings.Default;
            switch (field)
            {
                case "StanceWidth": settings.StanceWidth = value; break;
                case "ProbeHeight": settings.ProbeHeight = value; break;
                case "ProbeDepth": settings.ProbeDepth = value; break;
                case "ProbeAxis": settings.ProbeAxis = (FootProbeAxis)(int)value; break;
                case "LeadTime": settings.LeadTime = value; break;
                case "CrouchPerSpeed": settings.CrouchPerSpeed = value; break;
                case "MaxCrouchDepth": settings.MaxCrouchDepth = value; break;
                case "RecoveryTime": settings.RecoveryTime = value; break;
                default: Assert.Fail("unknown field " + field); break;
            }

            Assert.That(settings.Validate(), Is.EqualTo(expected));
        }
    }
}
