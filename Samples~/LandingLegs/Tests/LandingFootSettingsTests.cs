using System.Collections.Generic;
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

        static IEnumerable<TestCaseData> ClampCases()
        {
            foreach (TestCaseData bad in s_BadFields)
                yield return new TestCaseData(bad.Arguments).SetName(bad.TestName.Replace("Validate_", "Clamped_").Replace("_Reports", "_FixedFrom"));
        }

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
            Set(ref settings, field, value);

            Assert.That(settings.Validate(), Is.EqualTo(expected));
        }

        [TestCaseSource(nameof(ClampCases))]
        public void Clamped_BadField_PassesValidate(string field, float value, FootSettingsProblem expected)
        {
            LandingFootSettings settings = LandingFootSettings.Default;
            Set(ref settings, field, value);
            Assume.That(settings.Validate(), Is.EqualTo(expected));

            Assert.That(settings.Clamped().Validate(), Is.EqualTo(FootSettingsProblem.None));
        }

        [Test]
        public void Clamped_BeyondLimitsAndNaN_TakesLimitOrDefault()
        {
            LandingFootSettings settings = LandingFootSettings.Default;
            settings.StanceWidth = -3f;
            settings.ProbeHeight = FootPlacementLimits.MaxProbeLength * 5f;
            settings.ProbeDepth = float.NaN;
            settings.LeadTime = 0f;
            settings.ProbeAxis = (FootProbeAxis)42;

            LandingFootSettings clamped = settings.Clamped();

            Assert.That(clamped.StanceWidth, Is.EqualTo(0f));
            Assert.That(clamped.ProbeHeight, Is.EqualTo(FootPlacementLimits.MaxProbeLength));
            Assert.That(clamped.ProbeDepth, Is.EqualTo(LandingFootSettings.Default.ProbeDepth));
            Assert.That(clamped.LeadTime, Is.EqualTo(FootPlacementLimits.MinLeadTime));
            Assert.That(clamped.ProbeAxis, Is.EqualTo(FootProbeAxis.Gravity));
            Assert.That(clamped.RecoveryTime, Is.EqualTo(settings.RecoveryTime), "an in-range field is kept");
        }

        [Test]
        public void Clamped_ValidSettings_Unchanged()
        {
            LandingFootSettings settings = LandingFootSettings.Default;
            settings.StanceWidth = 1.25f;
            settings.ProbeAxis = FootProbeAxis.SurfaceNormal;
            settings.MaxCrouchDepth = FootPlacementLimits.MaxCrouchDepth;

            Assert.That(settings.Clamped(), Is.EqualTo(settings));
        }

        static void Set(ref LandingFootSettings settings, string field, float value)
        {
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
        }
    }
}
