using System;

namespace Touchdown.Display
{
    /// <summary>
    /// An engine-free RGBA colour for the display helpers (the editor and the arc renderer convert it to Unity's <c>Color</c>).
    /// Channels are 0–1 floats as authored in a colour picker (gamma space, like UnityEngine.Color from a ColorField); the constructor clamps them and turns NaN into 0.
    /// A readonly value: nothing here allocates except <see cref="ToHex"/>, which builds a string for saving preferences.
    /// </summary>
    internal readonly struct DisplayColor : IEquatable<DisplayColor>
    {
        /// <summary>Red, [0, 1].</summary>
        public readonly float R;

        /// <summary>Green, [0, 1].</summary>
        public readonly float G;

        /// <summary>Blue, [0, 1].</summary>
        public readonly float B;

        /// <summary>Opacity, [0, 1] (0 = invisible).</summary>
        public readonly float A;

        /// <summary>Creates a colour; each channel is clamped to [0, 1], NaN becomes 0.</summary>
        /// <param name="r">Red.</param>
        /// <param name="g">Green.</param>
        /// <param name="b">Blue.</param>
        /// <param name="a">Opacity.</param>
        public DisplayColor(float r, float g, float b, float a)
        {
            R = Clamp01(r);
            G = Clamp01(g);
            B = Clamp01(b);
            A = Clamp01(a);
        }

        /// <summary>The same colour with opacity <paramref name="alpha"/> (clamped to [0, 1], NaN gives 0).</summary>
        /// <param name="alpha">The new opacity.</param>
        /// <returns>The colour with its alpha replaced.</returns>
        public DisplayColor WithAlpha(float alpha) => new DisplayColor(R, G, B, alpha);

        /// <summary>The same colour with its opacity multiplied by <paramref name="factor"/> (result clamped to [0, 1]).</summary>
        /// <param name="factor">Opacity multiplier, usually in [0, 1]; NaN gives a transparent colour.</param>
        /// <returns>The faded colour.</returns>
        public DisplayColor ScaleAlpha(float factor) => new DisplayColor(R, G, B, A * factor);

        /// <summary>Eight hex digits RRGGBBAA (upper case, no '#'), each channel rounded to the nearest of 256 levels. Allocates the string.</summary>
        /// <returns>For example "FF8000FF" for opaque orange.</returns>
        public string ToHex()
        {
            Span<char> digits = stackalloc char[8];
            WriteByte(digits, 0, R);
            WriteByte(digits, 2, G);
            WriteByte(digits, 4, B);
            WriteByte(digits, 6, A);
            return new string(digits);
        }

        /// <summary>
        /// Reads "RRGGBB" or "RRGGBBAA" (optionally after a '#', hex digits in either case; alpha 1 when omitted).
        /// Never throws: null, a wrong length or a non-hex digit returns false and <paramref name="color"/> = <paramref name="fallback"/>.
        /// </summary>
        /// <param name="text">The text to read.</param>
        /// <param name="fallback">The colour to return on failure.</param>
        /// <param name="color">The colour read, or <paramref name="fallback"/>.</param>
        /// <returns>True when <paramref name="text"/> was a valid colour.</returns>
        public static bool TryParseHex(string text, DisplayColor fallback, out DisplayColor color)
        {
            color = fallback;
            if (text == null)
                return false;
            int start = text.Length > 0 && text[0] == '#' ? 1 : 0;
            int length = text.Length - start;
            if (length != 6 && length != 8)
                return false;
            if (!TryReadByte(text, start, out int r) || !TryReadByte(text, start + 2, out int g) || !TryReadByte(text, start + 4, out int b))
                return false;
            int a = 255;
            if (length == 8 && !TryReadByte(text, start + 6, out a))
                return false;
            color = new DisplayColor(r / 255f, g / 255f, b / 255f, a / 255f);
            return true;
        }

        /// <summary>True when all four channels are exactly equal.</summary>
        /// <param name="other">The colour to compare with.</param>
        /// <returns>Whether the channels match.</returns>
        public bool Equals(DisplayColor other) => R == other.R && G == other.G && B == other.B && A == other.A;

        /// <summary>True when <paramref name="obj"/> is a <see cref="DisplayColor"/> with the same channels.</summary>
        /// <param name="obj">Any object.</param>
        /// <returns>Whether it is an equal colour.</returns>
        public override bool Equals(object obj) => obj is DisplayColor other && Equals(other);

        /// <summary>A hash of the four channels.</summary>
        /// <returns>The hash code.</returns>
        public override int GetHashCode() => HashCode.Combine(R, G, B, A);

        /// <summary>"RGBA(r, g, b, a)" with three decimals, for test messages and logs. Allocates.</summary>
        /// <returns>The text.</returns>
        public override string ToString() =>
            string.Format(System.Globalization.CultureInfo.InvariantCulture, "RGBA({0:F3}, {1:F3}, {2:F3}, {3:F3})", R, G, B, A);

        static float Clamp01(float value) => value > 0f ? (value < 1f ? value : 1f) : 0f; // NaN fails the first test: 0

        static void WriteByte(Span<char> digits, int at, float channel)
        {
            int level = (int)Math.Round(channel * 255.0, MidpointRounding.AwayFromZero);
            digits[at] = HexDigit(level >> 4);
            digits[at + 1] = HexDigit(level & 15);
        }

        static char HexDigit(int value) => (char)(value < 10 ? '0' + value : 'A' + value - 10);

        static bool TryReadByte(string text, int at, out int value)
        {
            int high = HexValue(text[at]);
            int low = HexValue(text[at + 1]);
            value = (high << 4) | low;
            return high >= 0 && low >= 0;
        }

        static int HexValue(char c)
        {
            if (c >= '0' && c <= '9')
                return c - '0';
            if (c >= 'a' && c <= 'f')
                return c - 'a' + 10;
            if (c >= 'A' && c <= 'F')
                return c - 'A' + 10;
            return -1;
        }
    }
}
