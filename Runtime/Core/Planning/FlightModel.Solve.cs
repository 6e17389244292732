using System;
using System.Numerics;

namespace Touchdown
{
    internal partial struct FlightModel
    {

        /// <summary>Bracket expansions in the speed along gravity.</summary>
        const int k_MaxExpansions = 24;

        /// <summary>Illinois iterations in the speed along gravity.</summary>
        const int k_MaxAlongIterations = 40;

        /// <summary>Re-runs that settle the speed across gravity (only the speed cap couples it to the other component).</summary>
        const int k_MaxAcrossPasses = 4;

        /// <summary>
        /// The launch velocity whose path passes through <paramref name="aim"/> at <paramref name="time"/>, within
        /// <paramref name="accuracy"/> (world units) and <see cref="SpeedLimit"/>.
        /// <para>
        /// Without controller tweaks and below the cap the path is affine in the launch velocity, x(τ; v) = x(τ; 0) + slope·v,
        /// so v = (aim − x(τ; 0)) / slope is exact (the parabola's v = (d − g·τ²/2)/τ in the analytic model) and one more
        /// affine step removes float rounding. Otherwise the two components are solved apart, in the frame of gravity: across
        /// gravity the motion is damping alone, still affine, so the across speed follows from the same slope; along gravity the
        /// rise/fall multipliers and the terminal speed bend it, but the position at τ still grows with the launch speed along
        /// up, so that speed is bracketed and found by the Illinois method. The speed cap couples the two, so the across speed
        /// is settled again after each along step. A rise multiplier above the fall one makes the engine's path jump when a
        /// step's velocity crosses zero; an aim inside such a jump has no solution and the solve fails.
        /// </para>
        /// </summary>
        public bool TrySolve(Vector2 aim, double time, float accuracy, out Vector2 velocity)
        {
            velocity = Vector2.Zero;
            Nearest = false;
            double slope = Slope(time);
            if (!(slope > 0.0) || !TryPositionAt(Vector2.Zero, time, out Vector2 drift))
                return false;
            velocity = (aim - drift) / (float)slope;
            if (!FiniteMath.IsWithin(velocity, PredictionLimits.MaxSpeed) || !TryMiss(velocity, aim, time, out Vector2 miss))
                return false;
            if (miss.Length() > accuracy && m_Linear)
            {
                velocity -= miss / (float)slope;
                if (!FiniteMath.IsWithin(velocity, PredictionLimits.MaxSpeed) || !TryMiss(velocity, aim, time, out miss))
                    return false;
            }
            if (miss.Length() <= accuracy)
            {
                velocity = Canonical(velocity);
                return velocity.Length() <= m_SpeedLimit;
            }
            return TrySolveAlong(aim, time, accuracy, slope, ref velocity);
        }

        /// <summary>Brackets and finds the launch speed along up (see <see cref="TrySolve"/>); the across speed follows each step.</summary>
        bool TrySolveAlong(Vector2 aim, double time, float accuracy, double slope, ref Vector2 velocity)
        {
            Vector2 up = m_Gravity.Up;
            var across = new Vector2(up.Y, -up.X);
            float w = Vector2.Dot(velocity, across);
            float ua = Vector2.Dot(velocity, up);
            float target = 0.7f * accuracy; // both components within this keep the miss within the accuracy
            if (!TryAlong(aim, time, slope, target, across, up, ref w, ua, out float fa, out bool settled))
                return false;

            // Expand from the affine start until the along miss changes sign (it grows with the along speed); the first step
            // is the affine model's (miss / slope, a little long so it usually crosses), then each one doubles.
            float step = Math.Max(1e-4f, 1.25f * (float)(Math.Abs(fa) / slope));
            float ub = ua, fb = fa;
            for (int i = 0; i < k_MaxExpansions && Math.Sign(fb) == Math.Sign(fa) && fa != 0f; i++, step *= 2f)
            {
                ua = ub;
                fa = fb;
                ub = ua - Math.Sign(fa) * step;
                if (!(Math.Abs(ub) <= PredictionLimits.MaxSpeed) || !TryAlong(aim, time, slope, target, across, up, ref w, ub, out fb, out settled))
                    return false;
            }
            if (Math.Sign(fb) == Math.Sign(fa) && fa != 0f)
                return false;

            // Illinois: regula falsi that halves the value kept at an end that survives twice.
            int side = 0;
            float u = ub, f = fb;
            for (int i = 0; i < k_MaxAlongIterations && !(Math.Abs(f) <= target && settled); i++)
            {
                u = fb != fa ? (ua * fb - ub * fa) / (fb - fa) : 0.5f * (ua + ub);
                if (!(Math.Min(ua, ub) < u && u < Math.Max(ua, ub)))
                    u = 0.5f * (ua + ub);
                if (u == ua || u == ub)
                    break; // the bracket is down to adjacent floats: the aim lies in a jump of the path
                if (!TryAlong(aim, time, slope, target, across, up, ref w, u, out f, out settled))
                    return false;
                if (Math.Sign(f) == Math.Sign(fa))
                {
                    ua = u; fa = f;
                    if (side == -1) fb *= 0.5f;
                    side = -1;
                }
                else
                {
                    ub = u; fb = f;
                    if (side == 1) fa *= 0.5f;
                    side = 1;
                }
            }
            velocity = Canonical(w * across + u * up);
            bool solved = Math.Abs(f) <= target && settled;
            Nearest = !solved && settled && velocity.Length() <= m_SpeedLimit; // the aim lies in a jump: the closest path
            return solved && velocity.Length() <= m_SpeedLimit;
        }

        /// <summary>
        /// Runs the launch (w across, u along up) and returns the miss along up; corrects w by the across miss / slope and runs
        /// again while the across miss exceeds <paramref name="target"/> (a pass without the cap is exact).
        /// </summary>
        bool TryAlong(Vector2 aim, double time, double slope, float target, Vector2 across, Vector2 up, ref float w, float u,
            out float along, out bool settled)
        {
            along = 0f;
            settled = false;
            for (int pass = 0; pass < k_MaxAcrossPasses; pass++)
            {
                Vector2 v = w * across + u * up;
                if (!FiniteMath.IsWithin(v, PredictionLimits.MaxSpeed) || !TryMiss(v, aim, time, out Vector2 miss))
                    return false;
                along = Vector2.Dot(miss, up);
                float off = Vector2.Dot(miss, across);
                settled = Math.Abs(off) <= target;
                if (settled)
                    return true;
                w -= (float)(off / slope);
            }
            return true;
        }
    }
}
