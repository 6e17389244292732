using System;
using System.Numerics;

namespace Touchdown.Display
{
    /// <summary>
    /// The arithmetic behind the inspector's setup warnings, engine-free so it can be tested: a sampling step far from the physics
    /// step, a ground mask that holds the body's own layer, a probe that sticks out of the body's colliders. No allocation, no exceptions.
    /// </summary>
    internal static class SetupChecks
    {
        /// <summary>Relative difference between a closed-form model's step and <c>Time.fixedDeltaTime</c> above which the inspector warns (25 %).</summary>
        public const float StepMismatchTolerance = 0.25f;

        /// <summary>
        /// True when <paramref name="timeStep"/> differs from <paramref name="fixedDeltaTime"/> by more than
        /// <see cref="StepMismatchTolerance"/> of <paramref name="fixedDeltaTime"/>: the analytic and paper models then count samples
        /// that are not physics steps, and long chords can cut across thin platforms. False when either value is not a positive finite number.
        /// </summary>
        /// <param name="timeStep">The model's sampling step (seconds).</param>
        /// <param name="fixedDeltaTime">The physics step (seconds).</param>
        /// <returns>Whether to warn.</returns>
        public static bool StepFarFromFixedDeltaTime(float timeStep, float fixedDeltaTime)
        {
            if (!IsPositiveFinite(timeStep) || !IsPositiveFinite(fixedDeltaTime))
                return false;
            return Math.Abs(timeStep - fixedDeltaTime) > StepMismatchTolerance * fixedDeltaTime;
        }

        /// <summary>True when bit <paramref name="layer"/> of <paramref name="mask"/> is set; false for a layer outside [0, 31].</summary>
        /// <param name="mask">A layer mask (bit i = layer i).</param>
        /// <param name="layer">A layer index.</param>
        /// <returns>Whether the mask includes the layer.</returns>
        public static bool MaskIncludesLayer(int mask, int layer) => layer >= 0 && layer < 32 && (mask & (1 << layer)) != 0;

        /// <summary>
        /// Half extents of the axis-aligned box around a box of half extents <paramref name="halfSize"/> turned by
        /// <paramref name="degrees"/>: (|cos|·hx + |sin|·hy, |sin|·hx + |cos|·hy). Negative extents count as their magnitude;
        /// a non-finite angle counts as 0.
        /// </summary>
        /// <param name="halfSize">Half width and half height of the unturned box (world units).</param>
        /// <param name="degrees">Counter-clockwise rotation (degrees).</param>
        /// <returns>The bounding box's half extents.</returns>
        public static Vector2 TurnedHalfExtents(Vector2 halfSize, float degrees)
        {
            double radians = FiniteMath.IsFinite(degrees) ? degrees * (Math.PI / 180.0) : 0.0;
            double c = Math.Abs(Math.Cos(radians)), s = Math.Abs(Math.Sin(radians));
            double hx = Math.Abs(halfSize.X), hy = Math.Abs(halfSize.Y);
            return new Vector2((float)(c * hx + s * hy), (float)(s * hx + c * hy));
        }

        /// <summary>
        /// True when the probe's box (centre ± half extents) reaches more than <paramref name="tolerance"/> beyond the colliders' box
        /// on any side: a probe larger than the body reports contacts physics will not (earlier, or on ledges the body misses).
        /// False when any input is not finite.
        /// </summary>
        /// <param name="probeCentre">Centre of the probe's bounding box (world units).</param>
        /// <param name="probeHalf">Half extents of the probe's bounding box.</param>
        /// <param name="bodyCentre">Centre of the body colliders' bounding box.</param>
        /// <param name="bodyHalf">Half extents of the body colliders' bounding box.</param>
        /// <param name="tolerance">Slack allowed on each side (world units, ≥ 0; e.g. the contact offset).</param>
        /// <returns>Whether the probe sticks out.</returns>
        public static bool ProbeExceedsBody(Vector2 probeCentre, Vector2 probeHalf, Vector2 bodyCentre, Vector2 bodyHalf, float tolerance)
        {
            if (!FiniteMath.IsFinite(probeCentre) || !FiniteMath.IsFinite(probeHalf) || !FiniteMath.IsFinite(bodyCentre)
                || !FiniteMath.IsFinite(bodyHalf) || !FiniteMath.IsFinite(tolerance))
                return false;
            Vector2 probeMin = probeCentre - Vector2.Abs(probeHalf), probeMax = probeCentre + Vector2.Abs(probeHalf);
            Vector2 bodyMin = bodyCentre - Vector2.Abs(bodyHalf), bodyMax = bodyCentre + Vector2.Abs(bodyHalf);
            float slack = Math.Max(0f, tolerance);
            return probeMin.X < bodyMin.X - slack || probeMin.Y < bodyMin.Y - slack
                || probeMax.X > bodyMax.X + slack || probeMax.Y > bodyMax.Y + slack;
        }

        static bool IsPositiveFinite(float value) => value > 0f && !float.IsPositiveInfinity(value);
    }
}
