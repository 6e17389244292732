using NUnit.Framework;
using Touchdown.Display;

namespace Touchdown.Tests.Display
{
    public class DisplayColorTests
    {
        static readonly TestCaseData[] s_ConstructorChannelCases =
        {
            new TestCaseData(0.25f, 0.25f).SetName("Constructor_ChannelInRange_Kept"),
            new TestCaseData(1.5f, 1f).SetName("Constructor_ChannelAboveOne_ClampedToOne"),
            new TestCaseData(-0.2f, 0f).SetName("Constructor_NegativeChannel_ClampedToZero"),
            new TestCaseData(float.NaN, 0f).SetName("Constructor_NaNChannel_Zero"),
            new TestCaseData(float.PositiveInfinity, 1f).SetName("Constructor_InfiniteChannel_One"),
        };

        [TestCaseSource(nameof(s_ConstructorChannelCases))]
        public void Constructor_Channel_Clamped(float value, float expected)
        {
            var color = new DisplayColor(value, value, value, value);
            Assert.That(color.R, Is.EqualTo(expected));
            Assert.That(color.G, Is.EqualTo(expected));
            Assert.That(color.B, Is.EqualTo(expected));
            Assert.That(color.A, Is.EqualTo(expected));
        }

        [Test]
        public void ScaleAlpha_Half_HalvesOpacityOnly()
        {
            DisplayColor faded = new DisplayColor(0.2f, 0.4f, 0.6f, 0.8f).ScaleAlpha(0.5f);
            Assert.That(faded.A, Is.EqualTo(0.4f).Within(1e-6f));
            Assert.That(faded.R, Is.EqualTo(0.2f));
            Assert.That(faded.G, Is.EqualTo(0.4f));
            Assert.That(faded.B, Is.EqualTo(0.6f));
        }

        [Test]
        public void WithAlpha_AboveOne_ClampedToOne()
        {
            Assert.That(new DisplayColor(0f, 0f, 0f, 0.1f).WithAlpha(3f).A, Is.EqualTo(1f));
        }

        [Test]
        public void ToHex_KnownColor_RoundsEachChannelToNearestByte()
        {
            // 0.5·255 = 127.5 → 128 = 0x80 (half away from zero); 0.25·255 = 63.75 → 64 = 0x40.
            Assert.That(new DisplayColor(1f, 0.5f, 0f, 0.25f).ToHex(), Is.EqualTo("FF800040"));
        }

        static readonly TestCaseData[] s_TryParseHexValidCases =
        {
            new TestCaseData("FF800040", 255, 128, 0, 64).SetName("TryParseHex_EightDigits_ReadsAllChannels"),
            new TestCaseData("#ff8000", 255, 128, 0, 255).SetName("TryParseHex_HashAndSixLowerCaseDigits_OpaqueColor"),
            new TestCaseData("0a0B0c0D", 10, 11, 12, 13).SetName("TryParseHex_MixedCase_ReadsDigits"),
        };

        [TestCaseSource(nameof(s_TryParseHexValidCases))]
        public void TryParseHex_Valid_ReadsBytes(string text, int r, int g, int b, int a)
        {
            Assert.That(DisplayColor.TryParseHex(text, default, out DisplayColor color), Is.True);
            Assert.That(color.R, Is.EqualTo(r / 255f).Within(1e-6f));
            Assert.That(color.G, Is.EqualTo(g / 255f).Within(1e-6f));
            Assert.That(color.B, Is.EqualTo(b / 255f).Within(1e-6f));
            Assert.That(color.A, Is.EqualTo(a / 255f).Within(1e-6f));
        }

        static readonly TestCaseData[] s_TryParseHexInvalidCases =
        {
            new TestCaseData(null).SetName("TryParseHex_Null_FalseAndFallback"),
            new TestCaseData("").SetName("TryParseHex_Empty_FalseAndFallback"),
            new TestCaseData("#").SetName("TryParseHex_HashOnly_FalseAndFallback"),
            new TestCaseData("12345").SetName("TryParseHex_FiveDigits_FalseAndFallback"),
            new TestCaseData("1234567").SetName("TryParseHex_SevenDigits_FalseAndFallback"),
            new TestCaseData("GG0000").SetName("TryParseHex_NonHexDigit_FalseAndFallback"),
            new TestCaseData("FF00 0FF").SetName("TryParseHex_Space_FalseAndFallback"),
        };

        [TestCaseSource(nameof(s_TryParseHexInvalidCases))]
        public void TryParseHex_Invalid_FalseAndFallback(string text)
        {
            var fallback = new DisplayColor(0.1f, 0.2f, 0.3f, 0.4f);
            Assert.That(DisplayColor.TryParseHex(text, fallback, out DisplayColor color), Is.False);
            Assert.That(color, Is.EqualTo(fallback));
        }

        [Test]
        public void TryParseHex_OfToHex_WithinHalfAByte()
        {
            var original = new DisplayColor(0.123f, 0.456f, 0.789f, 0.987f);
            Assert.That(DisplayColor.TryParseHex(original.ToHex(), default, out DisplayColor back), Is.True);
            const float halfByte = 0.5f / 255f + 1e-6f;
            Assert.That(back.R, Is.EqualTo(original.R).Within(halfByte));
            Assert.That(back.G, Is.EqualTo(original.G).Within(halfByte));
            Assert.That(back.B, Is.EqualTo(original.B).Within(halfByte));
            Assert.That(back.A, Is.EqualTo(original.A).Within(halfByte));
        }
    }
}
