using System;
using System.Globalization;
using System.Numerics;

namespace Touchdown.Properties
{
    /// <summary>Bit-exact comparison and exact printing of results (determinism properties compare every field's bits).</summary>
    public static class ResultBits
    {
        /// <summary>True when every field of the two results has identical bits (NaN payloads and the sign of zero included).</summary>
        /// <param name="a">First result.</param>
        /// <param name="b">Second result.</param>
        /// <returns>Bitwise equality.</returns>
        public static bool Identical(in LandingResult a, in LandingResult b) =>
            a.Status == b.Status && Same(a.Point, b.Point) && Same(a.CenterOfMass, b.CenterOfMass) && Same(a.Normal, b.Normal)
            && Same(a.Time, b.Time) && a.Step == b.Step && Same(a.ImpactVelocity, b.ImpactVelocity) && Same(a.SurfaceAngle, b.SurfaceAngle)
            && a.Surface == b.Surface && a.CastCount == b.CastCount && a.SurfaceId == b.SurfaceId;

        /// <summary>True when the first <paramref name="count"/> points have identical bits.</summary>
        /// <param name="a">First path.</param>
        /// <param name="b">Second path.</param>
        /// <param name="count">Points to compare.</param>
        /// <returns>Bitwise equality.</returns>
        public static bool Identical(ReadOnlySpan<Vector2> a, ReadOnlySpan<Vector2> b, int count)
        {
            for (int i = 0; i < count; i++)
            {
                if (!Same(a[i], b[i]))
                    return false;
            }
            return true;
        }

        /// <summary>Bitwise float equality.</summary>
        /// <param name="a">First.</param>
        /// <param name="b">Second.</param>
        /// <returns>True when the bits match.</returns>
        public static bool Same(float a, float b) => BitConverter.SingleToInt32Bits(a) == BitConverter.SingleToInt32Bits(b);

        /// <summary>Bitwise vector equality.</summary>
        /// <param name="a">First.</param>
        /// <param name="b">Second.</param>
        /// <returns>True when the bits of both components match.</returns>
        public static bool Same(Vector2 a, Vector2 b) => Same(a.X, b.X) && Same(a.Y, b.Y);

        /// <summary>Every field, exactly, for failure reports.</summary>
        /// <param name="r">The result.</param>
        /// <returns>One line.</returns>
        public static string Describe(in LandingResult r) =>
            r.Status + " point " + SceneShape.Format(r.Point) + " body " + SceneShape.Format(r.CenterOfMass) + " normal " + SceneShape.Format(r.Normal)
            + " time " + r.Time.ToString("R", CultureInfo.InvariantCulture) + " step " + r.Step + " velocity " + SceneShape.Format(r.ImpactVelocity)
            + " angle " + r.SurfaceAngle.ToString("R", CultureInfo.InvariantCulture) + " surface " + r.Surface + " casts " + r.CastCount + " id " + r.SurfaceId;
    }
}
