using System;
using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// Analytic two-bone inverse kinematics in the plane (law of cosines), the engine-free counterpart of the
    /// two-bone case of Unity 2D IK's limb solver. Pure and allocation-free; never throws and never returns NaN.
    /// </summary>
    public static class TwoBoneIk
    {
        /// <summary>Largest coordinate or bone length accepted (world units); anything beyond gives <see cref="TwoBoneIkStatus.InvalidInput"/>.</summary>
        public const float MaxMagnitude = FootPlacementLimits.MaxCoordinate;

        /// <summary>
        /// How far outside [|L1 − L2|, L1 + L2] a target may lie and still count as <see cref="TwoBoneIkStatus.Reached"/>,
        /// as a fraction of the limb length L1 + L2 (so a target exactly at full extension is reached despite rounding).
        /// </summary>
        public const float RelativeReachTolerance = 1e-6f;

        /// <summary>The direction used when none can be taken from the target (target at the root) and the caller gives none: −Y, a hanging leg.</summary>
        public static Vector2 DefaultFallbackDirection => new Vector2(0f, -1f);

        /// <summary>Solves with <see cref="DefaultFallbackDirection"/> (−Y) as the direction for a target at the root or invalid input.</summary>
        /// <param name="root">Root (hip) position (world units).</param>
        /// <param name="upperLength">Upper bone length L1 (world units, ≥ 0).</param>
        /// <param name="lowerLength">Lower bone length L2 (world units, ≥ 0).</param>
        /// <param name="target">Where the end (foot) should go (world units).</param>
        /// <param name="bend">Which side of the root→target line the joint goes.</param>
        /// <returns>The pose; see <see cref="Solve(Vector2, float, float, Vector2, BendDirection, Vector2)"/> for every case.</returns>
        public static TwoBonePose Solve(Vector2 root, float upperLength, float lowerLength, Vector2 target, BendDirection bend) =>
            Solve(root, upperLength, lowerLength, target, bend, DefaultFallbackDirection);

        /// <summary>
        /// Places the joint so that the end reaches <paramref name="target"/>, or gets as close as the bones allow.
        /// <list type="bullet">
        /// <item><description>Target within [|L1 − L2|, L1 + L2]: end on the target, <see cref="TwoBoneIkStatus.Reached"/>.</description></item>
        /// <item><description>Farther: limb straight along root→target, end at L1 + L2, <see cref="TwoBoneIkStatus.TooFar"/>.</description></item>
        /// <item><description>Closer: limb fully folded (<see cref="TwoBonePose.KneeAngle"/> ±π), end at |L1 − L2| along root→target, <see cref="TwoBoneIkStatus.TooClose"/>.</description></item>
        /// <item><description>A zero-length bone: the other bone points at the target (straight limb). Both zero: every point at the root.</description></item>
        /// <item><description>Target exactly at the root: <paramref name="fallbackDirection"/> stands in for root→target.</description></item>
        /// <item><description>NaN/infinite/negative/huge input: a straight limb from the root (the origin if the root is bad) along
        /// <paramref name="fallbackDirection"/>, bad lengths taken as 0, <see cref="TwoBoneIkStatus.InvalidInput"/>.</description></item>
        /// </list>
        /// </summary>
        /// <param name="root">Root (hip) position (world units).</param>
        /// <param name="upperLength">Upper bone length L1 (world units, in [0, <see cref="MaxMagnitude"/>]).</param>
        /// <param name="lowerLength">Lower bone length L2 (world units, in [0, <see cref="MaxMagnitude"/>]).</param>
        /// <param name="target">Where the end (foot) should go (world units).</param>
        /// <param name="bend">Which side of the root→target line the joint goes; any undefined value counts as counterclockwise.</param>
        /// <param name="fallbackDirection">Stand-in for root→target when the target is at the root or the input is invalid (any length; a zero or non-finite one means −Y).</param>
        /// <returns>The pose; always finite.</returns>
        public static TwoBonePose Solve(
            Vector2 root, float upperLength, float lowerLength, Vector2 target, BendDirection bend, Vector2 fallbackDirection)
        {
            UnitOrDown(fallbackDirection.X, fallbackDirection.Y, out double ux, out double uy);
            if (!IsValidPoint(root) || !IsValidPoint(target) || !IsValidLength(upperLength) || !IsValidLength(lowerLength))
                return Straight(root, upperLength, lowerLength, ux, uy);

            double l1 = upperLength, l2 = lowerLength;
            double dx = (double)target.X - root.X, dy = (double)target.Y - root.Y;
            double d = Math.Sqrt(dx * dx + dy * dy);
            if (d > 0.0)
            {
                ux = dx / d;
                uy = dy / d;
            }

            double maxReach = l1 + l2, minReach = Math.Abs(l1 - l2);
            double tolerance = RelativeReachTolerance * maxReach;
            TwoBoneIkStatus status = d > maxReach + tolerance ? TwoBoneIkStatus.TooFar
                : d < minReach - tolerance ? TwoBoneIkStatus.TooClose
                : TwoBoneIkStatus.Reached;
            // Within the tolerance of either limit the limb snaps to exactly straight or exactly folded: acos is ill-conditioned
            // near ±1 (a target 1e-8 short of full extension would otherwise kink the knee by ~1e-4), and the end then misses
            // the target by at most the tolerance.
            double reach = d >= maxReach - tolerance ? maxReach
                : d <= minReach + tolerance ? minReach
                : d;

            // Law of cosines on the triangle root–joint–end with sides L1, L2 and the clamped reach r:
            //   cos A = (r² + L1² − L2²) / (2·L1·r)    A: angle at the root between the upper bone and root→end
            //   cos B = (r² − L1² − L2²) / (2·L1·L2)   B = π − (interior angle at the joint): the lower bone's turn from the upper one
            // With s = +1 (counterclockwise) or −1 and φ the angle of root→target:
            //   upper = φ + s·A,   lower = upper − s·B,   joint = root + L1·dir(upper),   end = joint + L2·dir(lower).
            // At the limits: straight (r = L1 + L2) A = B = 0; folded (r = |L1 − L2|) B = π and A = 0 when L1 > L2, π when L1 < L2;
            // r = 0 only when L1 = L2 (folded onto the root), where cos A → 0 as r → 0, so A = π/2.
            // A zero-length bone makes the limb a single straight bone: A = B = 0.
            double cosA, cosB;
            if (l1 == 0.0 || l2 == 0.0 || reach == maxReach)
            {
                cosA = 1.0;
                cosB = 1.0;
            }
            else if (reach == minReach)
            {
                cosA = reach == 0.0 ? 0.0 : l1 > l2 ? 1.0 : -1.0; // folded: upper bone toward (L1 > L2) or away from the target
                cosB = -1.0;
            }
            else
            {
                cosA = (reach * reach + l1 * l1 - l2 * l2) / (2.0 * l1 * reach);
                cosB = (reach * reach - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
            }

            double s = bend == BendDirection.Clockwise ? -1.0 : 1.0;
            double angleA = Math.Acos(Clamp11(cosA));
            double angleB = Math.Acos(Clamp11(cosB));
            double upper = Math.Atan2(uy, ux) + s * angleA;
            double lower = upper - s * angleB;

            double jx = root.X + l1 * Math.Cos(upper), jy = root.Y + l1 * Math.Sin(upper);
            double ex = jx + l2 * Math.Cos(lower), ey = jy + l2 * Math.Sin(lower);
            return new TwoBonePose(
                root,
                new Vector2((float)jx, (float)jy),
                new Vector2((float)ex, (float)ey),
                (float)Math.Atan2(Math.Sin(upper), Math.Cos(upper)),
                (float)(-s * angleB),
                status);
        }

        /// <summary>The invalid-input fallback: a straight limb along (ux, uy) from the root, or from the origin when the root is bad.</summary>
        static TwoBonePose Straight(Vector2 root, float upperLength, float lowerLength, double ux, double uy)
        {
            Vector2 origin = IsValidPoint(root) ? root : Vector2.Zero;
            double l1 = IsValidLength(upperLength) ? upperLength : 0.0;
            double l2 = IsValidLength(lowerLength) ? lowerLength : 0.0;
            var joint = new Vector2((float)(origin.X + ux * l1), (float)(origin.Y + uy * l1));
            var end = new Vector2((float)(origin.X + ux * (l1 + l2)), (float)(origin.Y + uy * (l1 + l2)));
            return new TwoBonePose(origin, joint, end, (float)Math.Atan2(uy, ux), 0f, TwoBoneIkStatus.InvalidInput);
        }

        static void UnitOrDown(float x, float y, out double ux, out double uy)
        {
            double length = Math.Sqrt((double)x * x + (double)y * y);
            if (length > 0.0 && !double.IsInfinity(length) && !double.IsNaN(length))
            {
                ux = x / length;
                uy = y / length;
            }
            else
            {
                ux = 0.0;
                uy = -1.0;
            }
        }

        static bool IsValidPoint(Vector2 p) => Finite.IsWithin(p, MaxMagnitude);

        static bool IsValidLength(float length) => length >= 0f && length <= MaxMagnitude; // false for NaN

        static double Clamp11(double value) => value < -1.0 ? -1.0 : value > 1.0 ? 1.0 : value;
    }
}
