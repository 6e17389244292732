using System;
using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>Draws the background grid with 1-2-5 spaced world-unit ticks along the bottom and left edges.</summary>
    internal static class GridPainter
    {
        /// <summary>A 1, 2 or 5 × 10^k spacing giving about <paramref name="count"/> intervals over <paramref name="range"/>.</summary>
        public static double NiceStep(double range, int count)
        {
            double raw = range / count;
            double magnitude = Math.Pow(10, Math.Floor(Math.Log10(raw)));
            double norm = raw / magnitude;
            return (norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10) * magnitude;
        }

        /// <summary>Most grid lines drawn per axis; a view far from the origin still gets about 10 (see <see cref="Ticks"/>).</summary>
        public const int MaxTicks = 40;

        /// <summary>Pixels between grid lines, about: room for a tick label such as "−12.5".</summary>
        const double k_TickPixels = 70;

        /// <summary>The grid spacing of <paramref name="view"/> (world units): a 1-2-5 step about <see cref="k_TickPixels"/> apart.</summary>
        public static double StepOf(Viewport view) => NiceStep(k_TickPixels / view.Scale, 1);

        public static void Paint(Svg svg, Viewport view)
        {
            double step = StepOf(view);
            int decimals = Math.Max(0, (int)-Math.Floor(Math.Log10(step) + 1e-9));
            double bottom = view.Top + view.Height, right = view.Left + view.Width;
            foreach (double x in Ticks(view.MinX, view.MaxX, step))
            {
                float px = view.PixelX(x);
                bool axis = Math.Abs(x) < step * 1e-6;
                svg.Raw("<line x1=\"" + Svg.N(px) + "\" y1=\"" + Svg.N(view.Top) + "\" x2=\"" + Svg.N(px) + "\" y2=\"" + Svg.N(bottom)
                    + "\" class=\"" + (axis ? "axis" : "grid") + "\"/>");
                svg.Text(px, bottom + 14, Svg.Label(x, decimals), "class=\"tick\" text-anchor=\"middle\"");
            }
            foreach (double y in Ticks(view.MinY, view.MaxY, step))
            {
                float py = view.PixelY(y);
                bool axis = Math.Abs(y) < step * 1e-6;
                svg.Raw("<line x1=\"" + Svg.N(view.Left) + "\" y1=\"" + Svg.N(py) + "\" x2=\"" + Svg.N(right) + "\" y2=\"" + Svg.N(py)
                    + "\" class=\"" + (axis ? "axis" : "grid") + "\"/>");
                svg.Text(view.Left - 6, py + 4, Svg.Label(y, decimals), "class=\"tick\" text-anchor=\"end\"");
            }
            svg.Text(right, bottom + 28, "x (m)", "class=\"tick\" text-anchor=\"end\"");
            double yLabelX = view.Left - 44, yLabelY = view.Top + view.Height / 2;
            svg.Text(yLabelX, yLabelY, "y (m)", "class=\"tick\" text-anchor=\"middle\" transform=\"rotate(-90 " + Svg.N(yLabelX) + " " + Svg.N(yLabelY) + ")\"");
        }

        /// <summary>
        /// The tick values k·step in [min, max], from the integer index k rather than by adding step (x += step stops moving once
        /// |x|/step passes 2^53), at most <see cref="MaxTicks"/> of them, and only values that differ from the one before (far
        /// from the origin, neighbouring k can round to the same double).
        /// </summary>
        public static List<double> Ticks(double min, double max, double step)
        {
            var ticks = new List<double>();
            if (!(step > 0) || double.IsInfinity(min) || double.IsInfinity(max) || double.IsNaN(min) || double.IsNaN(max))
                return ticks;
            double first = Math.Ceiling(min / step);
            for (int k = 0; k < MaxTicks; k++)
            {
                double x = (first + k) * step;
                if (x > max) break;
                if (ticks.Count > 0 && x <= ticks[ticks.Count - 1]) continue;
                ticks.Add(x);
            }
            return ticks;
        }
    }
}
