using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Turns a <see cref="JumpConstraint"/> into one flight time τ and velocity V(τ), the launch whose model path passes
    /// through the aim point at τ (<see cref="FlightModel.TrySolve"/>). Every constraint is one equation in τ:
    /// <list type="bullet">
    /// <item><description>flight time: τ itself;</description></item>
    /// <item><description>smallest speed: the minimum of |V(τ)|, which falls from +∞ (τ → 0, a straight shot) and rises again
    /// (τ → ∞, an ever higher lob); for the plain parabola |V|² = |d|²/τ² − d·g + |g|²τ²/4 is convex in τ²;</description></item>
    /// <item><description>speed s: |V(τ)| = s on either side of that minimum, the earlier root the low arc, the later the high;</description></item>
    /// <item><description>apex H: apex(V(τ)) = H after the apex minimum, where the target is reached on the way down.</description></item>
    /// </list>
    /// Searches run in ln τ, which spreads a straight shot's milliseconds and a lob's seconds evenly: a coarse grid first
    /// (times with no velocity within the limits read +∞, so the valley between a too-fast shot and a too-long lob is found
    /// whatever lies around it), then a golden-section search for the minimum between the best sample's neighbours, and the
    /// Illinois variant of regula falsi, bracketed by grid samples and falling back to bisection, for the roots.
    /// </summary>
    internal static class ArcSearch
    {
        /// <summary>Samples of the first, coarse pass over ln τ.</summary>
        const int k_GridPoints = 20;

        /// <summary>Samples of a search around an earlier solution, and its half-width in ln τ (±20 % in time).</summary>
        const int k_HintGridPoints = 5;
        const double k_HintWindow = 0.2;

        const int k_GoldenIterations = 16;
        const int k_RootIterations = 48;

        /// <summary>Relative accuracy of a constrained speed or apex height.</summary>
        const double k_RelativeAccuracy = 1e-6;

        /// <summary>The constraint is confirmed at the answer to this multiple of the search accuracy.</summary>
        const double k_Confirm = 10.0;

        /// <summary>Earliest flight time searched, in steps: a thousandth of a step is already a straight shot.</summary>
        const double k_EarliestSteps = 1e-3;

        /// <summary>Smallest bracket searched, in ln τ.</summary>
        const double k_Bracket = 1e-12;

        const double k_Golden = 0.6180339887498949; // (√5 − 1)/2

        /// <summary>
        /// Finds the flight time and velocity that meet <paramref name="constraint"/> on the arc asked for. With a
        /// <paramref name="hint"/> (the flight time of an earlier solve for a nearby aim, seconds; 0 for none) a narrow window
        /// around it is searched first, then the whole range.
        /// </summary>
        /// <returns>False when no velocity within the limits passes through <paramref name="aim"/> under the constraint.</returns>
        public static bool TrySolve(ref FlightModel model, in JumpConstraint constraint, bool highArc, Vector2 aim, float accuracy,
            double hint, out Vector2 velocity, out double time)
        {
            velocity = Vector2.Zero;
            time = 0.0;
            double earliest = k_EarliestSteps * model.Step;
            double latest = model.Window - model.Step;
            if (!(latest > earliest))
                return false;
            if (constraint.Fixed == JumpConstraint.Quantity.FlightTime)
            {
                time = constraint.Value;
                return time >= earliest && time <= latest && (model.TrySolve(aim, time, accuracy, out velocity) || model.Nearest);
            }
            bool speed = constraint.Fixed != JumpConstraint.Quantity.ApexHeight;
            if (!speed && model.Gravity.Magnitude == 0f)
                return false; // no gravity, no apex

            double lo = Math.Log(earliest), hi = Math.Log(latest);
            if (hint > 0.0)
            {
                double around = Math.Log(hint);
                double from = Math.Max(lo, around - k_HintWindow), to = Math.Min(hi, around + k_HintWindow);
                if (to > from && TrySearch(ref model, constraint, speed, highArc, aim, accuracy, from, to, k_HintGridPoints, true, out velocity, out time))
                    return true;
            }
            return TrySearch(ref model, constraint, speed, highArc, aim, accuracy, lo, hi, k_GridPoints, false, out velocity, out time);
        }

        /// <summary>
        /// One search over [lo, hi] in ln τ. Sampling the measure on a grid first: a straight shot above the speed limit, a
        /// lob beyond the window and an aim inside a jump of the path have no velocity (+∞), and the grid finds the valley
        /// between them. A <paramref name="local"/> search fails when the minimum it needs lies on its edge.
        /// </summary>
        static bool TrySearch(ref FlightModel model, in JumpConstraint constraint, bool speed, bool highArc, Vector2 aim, float accuracy,
            double lo, double hi, int points, bool local, out Vector2 velocity, out double time)
        {
            velocity = Vector2.Zero;
            time = 0.0;
            Span<double> grid = stackalloc double[points];
            double spacing = (hi - lo) / (points - 1);
            int best = -1;
            for (int k = 0; k < points; k++)
            {
                grid[k] = Sanitize(Measure(ref model, speed, aim, accuracy, lo + k * spacing, out _));
                if (!double.IsPositiveInfinity(grid[k]) && (best < 0 || grid[k] < grid[best]))
                    best = k;
            }
            if (best < 0)
                return false;
            double least = Minimum(ref model, speed, aim, accuracy,
                lo + Math.Max(0, best - 1) * spacing, lo + Math.Min(points - 1, best + 1) * spacing, out double atLeast);
            if (!(least <= grid[best]))
            {
                least = grid[best];
                atLeast = lo + best * spacing;
            }

            if (local && constraint.Fixed == JumpConstraint.Quantity.None && (best == 0 || best == points - 1))
                return false; // the smallest speed lies outside the window

            double root = atLeast;
            if (constraint.Fixed != JumpConstraint.Quantity.None)
            {
                double value = constraint.Value;
                double slack = k_RelativeAccuracy * Math.Max(value, 1.0);
                if (!(least <= value + slack))
                    return false; // even the best time needs more speed (or a higher apex) than asked for
                bool late = highArc || !speed; // an apex is met on the way down: the later root
                if (least < value - slack && !TryRoot(ref model, speed, value, slack, late, aim, accuracy, grid, best, lo, spacing, atLeast, least, out root))
                    return false;
            }

            time = Math.Exp(root);
            if (!model.TrySolve(aim, time, accuracy, out velocity) && !model.Nearest)
                return false;
            if (constraint.Fixed == JumpConstraint.Quantity.None)
                return true;
            // A root bracketed across a jump of the path is no root: the constraint must hold at the answer itself.
            double reached = speed ? velocity.Length() : model.Apex(velocity);
            return Math.Abs(reached - constraint.Value) <= k_Confirm * k_RelativeAccuracy * Math.Max(constraint.Value, 1.0);
        }

        /// <summary>
        /// The root of measure = <paramref name="value"/> on the early or late side of the minimum: the grid point nearest the
        /// minimum on that side whose measure exceeds the value brackets it with its inner neighbour (or the minimum itself).
        /// </summary>
        static bool TryRoot(ref FlightModel model, bool speed, double value, double slack, bool late, Vector2 aim, float accuracy,
            ReadOnlySpan<double> grid, int best, double lo, double spacing, double atLeast, double least, out double root)
        {
            root = atLeast;
            int direction = late ? 1 : -1;
            for (int k = best + direction; k >= 0 && k < grid.Length; k += direction)
            {
                if (!(grid[k] > value))
                    continue;
                int inner = k - direction;
                bool fromMinimum = inner == best;
                double a = fromMinimum ? atLeast : lo + inner * spacing;
                double fa = (fromMinimum ? least : grid[inner]) - value;
                return fa < 0.0 && Root(ref model, speed, value, aim, accuracy, a, fa, lo + k * spacing, grid[k] - value, slack, out root);
            }
            return false; // the root lies beyond the searched times (a lob longer than the window)
        }

        /// <summary>
        /// |V(τ)| (speed) or the apex height of V(τ) for τ = e^<paramref name="logTime"/>; +∞ when no velocity within the
        /// limits passes through the aim at that time, NaN once the budget is spent.
        /// </summary>
        static double Measure(ref FlightModel model, bool speed, Vector2 aim, float accuracy, double logTime, out Vector2 velocity)
        {
            if (!model.TrySolve(aim, Math.Exp(logTime), accuracy, out velocity) && !model.Nearest)
                return model.Exhausted ? double.NaN : double.PositiveInfinity;
            return speed ? velocity.Length() : model.Apex(velocity);
        }

        /// <summary>Golden-section search for the least measure over [lo, hi] (ln τ); returns it and where it is.</summary>
        static double Minimum(ref FlightModel model, bool speed, Vector2 aim, float accuracy, double lo, double hi, out double at)
        {
            double a = lo, b = hi;
            double c = b - k_Golden * (b - a), d = a + k_Golden * (b - a);
            double fc = Sanitize(Measure(ref model, speed, aim, accuracy, c, out _));
            double fd = Sanitize(Measure(ref model, speed, aim, accuracy, d, out _));
            for (int i = 0; i < k_GoldenIterations && b - a > k_Bracket && !model.Exhausted; i++)
            {
                if (fc <= fd)
                {
                    b = d; d = c; fd = fc;
                    c = b - k_Golden * (b - a);
                    fc = Sanitize(Measure(ref model, speed, aim, accuracy, c, out _));
                }
                else
                {
                    a = c; c = d; fc = fd;
                    d = a + k_Golden * (b - a);
                    fd = Sanitize(Measure(ref model, speed, aim, accuracy, d, out _));
                }
            }
            at = fc <= fd ? c : d;
            return model.Exhausted ? double.PositiveInfinity : Math.Min(fc, fd);
        }

        /// <summary>
        /// Root of measure − <paramref name="value"/> between a (value fa &lt; 0) and b (fb &gt; 0, possibly +∞), in ln τ.
        /// Illinois: regula falsi that halves the stale end's value when the same end survives twice; bisection whenever a
        /// value is infinite or the bracket failed to halve.
        /// </summary>
        static bool Root(ref FlightModel model, bool speed, double value, Vector2 aim, float accuracy,
            double a, double fa, double b, double fb, double slack, out double root)
        {
            root = a;
            double width = Math.Abs(b - a);
            int side = 0;
            for (int i = 0; i < k_RootIterations && !model.Exhausted; i++)
            {
                bool secant = !double.IsInfinity(fb) && !double.IsInfinity(fa) && fb != fa;
                double x = secant ? (a * fb - b * fa) / (fb - fa) : 0.5 * (a + b);
                if (!(Math.Min(a, b) < x && x < Math.Max(a, b)))
                    x = 0.5 * (a + b);
                double fx = Sanitize(Measure(ref model, speed, aim, accuracy, x, out _)) - value;
                if (Math.Abs(fx) <= slack || Math.Abs(b - a) <= k_Bracket)
                {
                    root = x;
                    return true;
                }
                if (fx < 0.0)
                {
                    a = x; fa = fx;
                    if (side == -1) fb *= 0.5;
                    side = -1;
                }
                else
                {
                    b = x; fb = fx;
                    if (side == 1) fa *= 0.5;
                    side = 1;
                }
                double now = Math.Abs(b - a);
                if (now > 0.5 * width && i % 2 == 1)
                {
                    // two steps without halving the bracket: bisect once
                    double m = 0.5 * (a + b);
                    double fm = Sanitize(Measure(ref model, speed, aim, accuracy, m, out _)) - value;
                    if (fm < 0.0) { a = m; fa = fm; } else { b = m; fb = fm; }
                    side = 0;
                    now = Math.Abs(b - a);
                }
                width = now;
            }
            return false;
        }

        static double Sanitize(double measure) => double.IsNaN(measure) ? double.PositiveInfinity : measure;
    }
}
