using System;
using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// The time curves of a landing, as pure functions of time so they can be tested and scrubbed: the IK blend weight that
    /// rises before touchdown and the crouch after it. No allocation, no exceptions; NaN inputs give 0.
    /// </summary>
    public static class LandingCurves
    {
        /// <summary>Peak of <see cref="CrouchDepth"/> as a fraction of the recovery time: the crouch is deepest at 1/3 of it.</summary>
        public const float CrouchPeakFraction = 1f / 3f;

        /// <summary>Hermite smoothstep 3x² − 2x³ of <paramref name="x"/> clamped to [0, 1]: 0 → 0, 1 → 1, zero slope at both ends. NaN gives 0.</summary>
        /// <param name="x">Curve parameter (any value; clamped).</param>
        /// <returns>The eased value in [0, 1].</returns>
        public static float Smoothstep(float x)
        {
            if (!(x > 0f))
                return 0f; // also NaN
            if (x >= 1f)
                return 1f;
            return x * x * (3f - 2f * x);
        }

        /// <summary>
        /// IK blend weight before touchdown: 0 while <paramref name="timeToLand"/> ≥ <paramref name="leadTime"/>, rising along a
        /// smoothstep to 1 at touchdown, 1 after it. With x = 1 − timeToLand / leadTime the weight is 3x² − 2x³; its slope is zero
        /// at both ends of the window, so the weight and its rate are continuous (C¹) where it meets the constant 0 and 1.
        /// </summary>
        /// <param name="timeToLand">Seconds until touchdown (≤ 0 once touching). NaN gives 0.</param>
        /// <param name="leadTime">Length of the blend window before touchdown (seconds, &gt; 0). NaN or ≤ 0 makes the weight a step: 1 when <paramref name="timeToLand"/> ≤ 0, else 0.</param>
        /// <returns>The weight in [0, 1].</returns>
        public static float BlendWeight(float timeToLand, float leadTime)
        {
            if (float.IsNaN(timeToLand))
                return 0f;
            if (!(leadTime > 0f) || float.IsPositiveInfinity(leadTime))
                return timeToLand <= 0f ? 1f : 0f;
            return Smoothstep(1f - timeToLand / leadTime);
        }

        /// <summary>Speed at which the body moves into the surface: max(0, −velocity · normal) (world units per second). A NaN or infinite product gives 0.</summary>
        /// <param name="impactVelocity">Body velocity at touchdown (world units per second).</param>
        /// <param name="unitNormal">Unit surface normal, away from the surface.</param>
        /// <returns>The approach speed along the normal, ≥ 0.</returns>
        public static float NormalImpactSpeed(Vector2 impactVelocity, Vector2 unitNormal)
        {
            float speed = -Vector2.Dot(impactVelocity, unitNormal);
            return speed > 0f && !float.IsInfinity(speed) ? speed : 0f; // false for NaN
        }

        /// <summary>
        /// Deepest crouch for a landing: <paramref name="depthPerSpeed"/> × <paramref name="normalImpactSpeed"/>, clamped to
        /// [0, <paramref name="maxDepth"/>] (and to <see cref="FootPlacementLimits.MaxCrouchDepth"/>). NaN or negative inputs give 0.
        /// </summary>
        /// <param name="normalImpactSpeed">Approach speed along the normal (world units per second, ≥ 0), see <see cref="NormalImpactSpeed"/>.</param>
        /// <param name="depthPerSpeed">Crouch depth per unit of that speed (seconds).</param>
        /// <param name="maxDepth">Deepest crouch allowed (world units).</param>
        /// <returns>The peak depth (world units, ≥ 0).</returns>
        public static float CrouchPeakDepth(float normalImpactSpeed, float depthPerSpeed, float maxDepth)
        {
            if (!(normalImpactSpeed > 0f) || !(depthPerSpeed > 0f) || !(maxDepth > 0f))
                return 0f;
            float cap = Math.Min(maxDepth, FootPlacementLimits.MaxCrouchDepth);
            return Math.Min(normalImpactSpeed * depthPerSpeed, cap);
        }

        /// <summary>
        /// Crouch depth (world units, ≥ 0) <paramref name="timeSinceContact"/> seconds after touchdown: 0 at contact, deepest
        /// (<paramref name="peakDepth"/>) at <see cref="CrouchPeakFraction"/> of <paramref name="recoveryTime"/>, back to 0 with zero slope
        /// at <paramref name="recoveryTime"/>, 0 before contact and after recovery. NaN or non-positive inputs give 0.
        /// </summary>
        /// <param name="timeSinceContact">Seconds since touchdown.</param>
        /// <param name="peakDepth">Deepest crouch (world units), usually from <see cref="CrouchPeakDepth"/>.</param>
        /// <param name="recoveryTime">Seconds from touchdown until the crouch is over (&gt; 0).</param>
        /// <returns>The depth; the rig lowers the hips by it.</returns>
        public static float CrouchDepth(float timeSinceContact, float peakDepth, float recoveryTime)
        {
            if (!(timeSinceContact > 0f) || !(peakDepth > 0f) || !(recoveryTime > 0f) || float.IsInfinity(peakDepth))
                return 0f;
            float x = timeSinceContact / recoveryTime;
            if (!(x < 1f))
                return 0f;

            // Crouch profile g(x) = (27/4)·x·(1 − x)², x = time / recovery time in [0, 1]:
            //   g(0) = 0          starts at the standing height, with a finite downward rate g'(0) = 27/4 (the body keeps moving
            //                     into the ground for a moment, as it did when it hit);
            //   g'(x) = (27/4)(1 − x)(1 − 3x) = 0 at x = 1/3, where g = (27/4)(1/3)(4/9) = 1: the peak is exactly peakDepth;
            //   g(1) = g'(1) = 0  settles back to standing with no jerk in position or velocity.
            float oneMinus = 1f - x;
            return peakDepth * (27f / 4f) * x * oneMinus * oneMinus;
        }
    }
}
