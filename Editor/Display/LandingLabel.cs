using System;

namespace Touchdown.Display
{
    /// <summary>
    /// The gizmo's label text, written into a caller's char buffer without allocating or touching culture settings:
    /// "0.42 s · step 21" for a landing (plus " · wall" or " · ceiling"), "touching" when the body already is, "no landing in
    /// 10.00 s" when the window was searched in vain, and a short reason when the prediction could not run.
    /// Seconds are shown with two decimals, rounded half away from zero. <see cref="LabelCache"/> turns the text into strings only when it changes.
    /// </summary>
    internal static class LandingLabel
    {
        /// <summary>Longest text <see cref="Format"/> writes; a buffer this long never truncates.</summary>
        public const int MaxLength = 48;

        /// <summary>Longest time shown in digits (seconds, far beyond <see cref="PredictionLimits.MaxPredictionTime"/>); anything longer shows "∞".</summary>
        public const float MaxShownSeconds = 99999.99f;

        const long k_Unknown = -1;               // NaN seconds: shown as "–"
        const long k_Huge = long.MaxValue;       // beyond MaxShownSeconds or +∞: shown as "∞"

        /// <summary>
        /// Writes the label of a prediction. Writes nothing for <see cref="LandingStatus.None"/>; truncates (never throws) when
        /// <paramref name="destination"/> is shorter than the text.
        /// </summary>
        /// <param name="destination">Where the characters go (at least <see cref="MaxLength"/> long to never truncate).</param>
        /// <param name="status">The prediction's status.</param>
        /// <param name="surface">The contact's surface (used by <see cref="LandingStatus.Landed"/> and <see cref="LandingStatus.StartedInside"/>).</param>
        /// <param name="seconds">Time to land for a landing; the searched window for <see cref="LandingStatus.NoLanding"/> (seconds). Negative counts as 0, NaN shows "–".</param>
        /// <param name="step">The fixed step of the contact (landings only; negative counts as 0).</param>
        /// <returns>Characters written.</returns>
        public static int Format(Span<char> destination, LandingStatus status, SurfaceKind surface, float seconds, int step)
        {
            long centiseconds = Centiseconds(seconds);
            Normalize(status, ref surface, ref centiseconds, ref step);
            return Write(destination, status, surface, centiseconds, step);
        }

        /// <summary>Seconds rounded to hundredths, half away from zero: what the label shows. Negative gives 0; NaN and huge values map to sentinels.</summary>
        internal static long Centiseconds(float seconds)
        {
            if (float.IsNaN(seconds))
                return k_Unknown;
            if (!(seconds > 0f))
                return 0;
            if (seconds > MaxShownSeconds)
                return k_Huge;
            return (long)Math.Round(seconds * 100.0, MidpointRounding.AwayFromZero);
        }

        // Drops the parts a status does not show, so equal texts have equal keys (LabelCache relies on it).
        internal static void Normalize(LandingStatus status, ref SurfaceKind surface, ref long centiseconds, ref int step)
        {
            bool contact = status == LandingStatus.Landed || status == LandingStatus.StartedInside;
            if (!contact)
                surface = SurfaceKind.None;
            if (status != LandingStatus.Landed && status != LandingStatus.NoLanding)
                centiseconds = 0;
            if (status != LandingStatus.Landed || step < 0)
                step = 0;
        }

        internal static int Write(Span<char> d, LandingStatus status, SurfaceKind surface, long centiseconds, int step)
        {
            int n = 0;
            switch (status)
            {
                case LandingStatus.None:
                    return 0;
                case LandingStatus.Landed:
                    Seconds(d, ref n, centiseconds);
                    Text(d, ref n, " \u00B7 step ");
                    Digits(d, ref n, step);
                    break;
                case LandingStatus.StartedInside:
                    Text(d, ref n, "touching");
                    break;
                case LandingStatus.NoLanding:
                    Text(d, ref n, "no landing in ");
                    Seconds(d, ref n, centiseconds);
                    break;
                case LandingStatus.Stationary:
                    Text(d, ref n, "not moving");
                    break;
                case LandingStatus.LeftWorld:
                    Text(d, ref n, "leaves the world");
                    break;
                case LandingStatus.InvalidLaunch:
                    Text(d, ref n, "invalid launch");
                    break;
                case LandingStatus.InvalidSettings:
                    Text(d, ref n, "invalid settings");
                    break;
                case LandingStatus.UnsupportedProbe:
                    Text(d, ref n, "unsupported probe");
                    break;
                default:
                    Text(d, ref n, "unknown status");
                    break;
            }
            if (surface == SurfaceKind.Wall)
                Text(d, ref n, " \u00B7 wall");
            else if (surface == SurfaceKind.Ceiling)
                Text(d, ref n, " \u00B7 ceiling");
            return n;
        }

        // "12.34 s"; the sentinels print "– s" and "∞ s".
        static void Seconds(Span<char> d, ref int n, long centiseconds)
        {
            if (centiseconds == k_Unknown)
                Put(d, ref n, '\u2013');
            else if (centiseconds == k_Huge)
                Put(d, ref n, '\u221E');
            else
            {
                Digits(d, ref n, centiseconds / 100);
                Put(d, ref n, '.');
                Put(d, ref n, (char)('0' + centiseconds / 10 % 10));
                Put(d, ref n, (char)('0' + centiseconds % 10));
            }
            Text(d, ref n, " s");
        }

        static void Digits(Span<char> d, ref int n, long value)
        {
            long scale = 1;
            while (value / scale >= 10)
                scale *= 10;
            for (; scale > 0; scale /= 10)
                Put(d, ref n, (char)('0' + value / scale % 10));
        }

        static void Text(Span<char> d, ref int n, string text)
        {
            for (int i = 0; i < text.Length; i++)
                Put(d, ref n, text[i]);
        }

        static void Put(Span<char> d, ref int n, char c)
        {
            if (n < d.Length)
                d[n++] = c;
        }
    }
}
