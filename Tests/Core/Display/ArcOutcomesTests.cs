using NUnit.Framework;
using Touchdown.Display;

namespace Touchdown.Tests.Display
{
    public class ArcOutcomesTests
    {
        static readonly TestCaseData[] s_FromCases =
        {
            new TestCaseData(LandingStatus.None, SurfaceKind.None, ArcOutcome.None).SetName("From_NoPrediction_None"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ground, ArcOutcome.Ground).SetName("From_LandedOnGround_Ground"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Wall, ArcOutcome.Wall).SetName("From_LandedOnWall_Wall"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.Ceiling, ArcOutcome.Ceiling).SetName("From_LandedOnCeiling_Ceiling"),
            new TestCaseData(LandingStatus.Landed, SurfaceKind.None, ArcOutcome.Ground).SetName("From_LandedWithoutSurface_Ground"),
            new TestCaseData(LandingStatus.StartedInside, SurfaceKind.Ground, ArcOutcome.Ground).SetName("From_StartedInsideGround_Ground"),
            new TestCaseData(LandingStatus.StartedInside, SurfaceKind.Wall, ArcOutcome.Wall).SetName("From_StartedInsideWall_Wall"),
            new TestCaseData(LandingStatus.NoLanding, SurfaceKind.None, ArcOutcome.NoLanding).SetName("From_NoLanding_NoLanding"),
            new TestCaseData(LandingStatus.NoLanding, SurfaceKind.Ground, ArcOutcome.NoLanding).SetName("From_NoLandingWithStraySurface_NoLanding"),
            new TestCaseData(LandingStatus.Stationary, SurfaceKind.None, ArcOutcome.NoLanding).SetName("From_Stationary_NoLanding"),
            new TestCaseData(LandingStatus.LeftWorld, SurfaceKind.None, ArcOutcome.NoLanding).SetName("From_LeftWorld_NoLanding"),
            new TestCaseData(LandingStatus.InvalidLaunch, SurfaceKind.None, ArcOutcome.Invalid).SetName("From_InvalidLaunch_Invalid"),
            new TestCaseData(LandingStatus.InvalidSettings, SurfaceKind.None, ArcOutcome.Invalid).SetName("From_InvalidSettings_Invalid"),
            new TestCaseData(LandingStatus.UnsupportedProbe, SurfaceKind.None, ArcOutcome.Invalid).SetName("From_UnsupportedProbe_Invalid"),
            new TestCaseData((LandingStatus)99, SurfaceKind.Ground, ArcOutcome.Invalid).SetName("From_UndefinedStatus_Invalid"),
        };

        // ArcOutcome is internal: the public test methods take it as object (boxed) and unbox it.
        [TestCaseSource(nameof(s_FromCases))]
        public void From_StatusAndSurface_Outcome(LandingStatus status, SurfaceKind surface, object expected)
        {
            Assert.That(ArcOutcomes.From(status, surface), Is.EqualTo((ArcOutcome)expected));
        }

        static readonly TestCaseData[] s_HasContactCases =
        {
            new TestCaseData(ArcOutcome.None, false).SetName("HasContact_None_False"),
            new TestCaseData(ArcOutcome.Ground, true).SetName("HasContact_Ground_True"),
            new TestCaseData(ArcOutcome.Wall, true).SetName("HasContact_Wall_True"),
            new TestCaseData(ArcOutcome.Ceiling, true).SetName("HasContact_Ceiling_True"),
            new TestCaseData(ArcOutcome.NoLanding, false).SetName("HasContact_NoLanding_False"),
            new TestCaseData(ArcOutcome.Invalid, false).SetName("HasContact_Invalid_False"),
        };

        [TestCaseSource(nameof(s_HasContactCases))]
        public void HasContact_Outcome_TrueOnlyForContacts(object outcome, bool expected)
        {
            Assert.That(ArcOutcomes.HasContact((ArcOutcome)outcome), Is.EqualTo(expected));
        }
    }
}
