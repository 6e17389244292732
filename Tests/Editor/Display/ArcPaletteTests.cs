using NUnit.Framework;
using Touchdown.Display;

namespace Touchdown.Tests.Display
{
    public class ArcPaletteTests
    {
        // Five colours that differ in every channel, so a swapped entry cannot pass.
        static ArcPalette Distinct() => new ArcPalette
        {
            Ground = new DisplayColor(0.1f, 0.1f, 0.1f, 0.9f),
            Wall = new DisplayColor(0.2f, 0.2f, 0.2f, 0.8f),
            Ceiling = new DisplayColor(0.3f, 0.3f, 0.3f, 0.7f),
            NoLanding = new DisplayColor(0.4f, 0.4f, 0.4f, 0.6f),
            Invalid = new DisplayColor(0.5f, 0.5f, 0.5f, 0.5f),
        };

        static readonly TestCaseData[] s_ColorForCases =
        {
            new TestCaseData(ArcOutcome.Ground, 0.1f).SetName("ColorFor_Ground_GroundEntry"),
            new TestCaseData(ArcOutcome.Wall, 0.2f).SetName("ColorFor_Wall_WallEntry"),
            new TestCaseData(ArcOutcome.Ceiling, 0.3f).SetName("ColorFor_Ceiling_CeilingEntry"),
            new TestCaseData(ArcOutcome.NoLanding, 0.4f).SetName("ColorFor_NoLanding_NoLandingEntry"),
            new TestCaseData(ArcOutcome.Invalid, 0.5f).SetName("ColorFor_Invalid_InvalidEntry"),
        };

        // ArcOutcome is internal: the public test method takes it as object (boxed) and unboxes it.
        [TestCaseSource(nameof(s_ColorForCases))]
        public void ColorFor_Outcome_ItsEntry(object outcome, float expectedRed)
        {
            Assert.That(Distinct().ColorFor((ArcOutcome)outcome).R, Is.EqualTo(expectedRed));
        }

        [Test]
        public void ColorFor_None_Transparent()
        {
            Assert.That(Distinct().ColorFor(ArcOutcome.None).A, Is.EqualTo(0f));
        }

        [Test]
        public void Default_EveryOutcome_VisibleAndDistinct()
        {
            ArcPalette palette = ArcPalette.Default;
            ArcOutcome[] shown = { ArcOutcome.Ground, ArcOutcome.Wall, ArcOutcome.Ceiling, ArcOutcome.NoLanding, ArcOutcome.Invalid };
            for (int i = 0; i < shown.Length; i++)
            {
                Assert.That(palette.ColorFor(shown[i]).A, Is.GreaterThan(0.5f), shown[i].ToString());
                for (int j = i + 1; j < shown.Length; j++)
                    Assert.That(palette.ColorFor(shown[i]), Is.Not.EqualTo(palette.ColorFor(shown[j])), shown[i] + " vs " + shown[j]);
            }
        }

        static readonly TestCaseData[] s_FadeFactorCases =
        {
            new TestCaseData(0, 6, 1f).SetName("FadeFactor_FirstStrip_One"),
            new TestCaseData(5, 6, ArcPalette.FadeEndFactor).SetName("FadeFactor_LastStrip_EndFactor"),
            new TestCaseData(1, 3, (1f + ArcPalette.FadeEndFactor) / 2f).SetName("FadeFactor_MiddleOfThree_Midway"),
            new TestCaseData(0, 1, 1f).SetName("FadeFactor_SingleStrip_One"),
            new TestCaseData(-3, 6, 1f).SetName("FadeFactor_NegativeIndex_ClampedToFirst"),
            new TestCaseData(40, 6, ArcPalette.FadeEndFactor).SetName("FadeFactor_IndexPastEnd_ClampedToLast"),
        };

        [TestCaseSource(nameof(s_FadeFactorCases))]
        public void FadeFactor_Strip_LinearFromOneToEnd(int chunk, int chunkCount, float expected)
        {
            Assert.That(ArcPalette.FadeFactor(chunk, chunkCount), Is.EqualTo(expected).Within(1e-6f));
        }

        [Test]
        public void FadeFactor_AlongArc_NonIncreasing()
        {
            float previous = float.PositiveInfinity;
            for (int chunk = 0; chunk < 10; chunk++)
            {
                float factor = ArcPalette.FadeFactor(chunk, 10);
                Assert.That(factor, Is.LessThanOrEqualTo(previous));
                previous = factor;
            }
        }

        [Test]
        public void ChunkColor_NoLandingLastStrip_AlphaFaded()
        {
            DisplayColor last = Distinct().ChunkColor(ArcOutcome.NoLanding, 5, 6);
            Assert.That(last.A, Is.EqualTo(0.6f * ArcPalette.FadeEndFactor).Within(1e-6f));
            Assert.That(last.R, Is.EqualTo(0.4f));
        }

        [Test]
        public void ChunkColor_GroundLastStrip_NotFaded()
        {
            Assert.That(Distinct().ChunkColor(ArcOutcome.Ground, 5, 6).A, Is.EqualTo(0.9f));
        }
    }
}
