using System.Numerics;

namespace Touchdown
{
    /// <summary>Finiteness, range and size checks shared by validation and bound code (no allocation, no exceptions).</summary>
    internal static class FiniteMath
    {
        /// <summary>True when <paramref name="value"/> is neither NaN nor infinite.</summary>
        public static bool IsFinite(float value) => !float.IsNaN(value) && !float.IsInfinity(value);

        /// <summary>True when both components are finite.</summary>
        public static bool IsFinite(Vector2 value) => IsFinite(value.X) && IsFinite(value.Y);

        /// <summary>|x| + |y| in double: a bound on the length, and the size float rounding scales with.</summary>
        public static double LengthL1(Vector2 value) => System.Math.Abs((double)value.X) + System.Math.Abs((double)value.Y);

        /// <summary>True when both components are finite and their magnitudes are at most <paramref name="limit"/>.</summary>
        public static bool IsWithin(Vector2 value, float limit) =>
            IsFinite(value) && System.Math.Abs(value.X) <= limit && System.Math.Abs(value.Y) <= limit;
    }
}
