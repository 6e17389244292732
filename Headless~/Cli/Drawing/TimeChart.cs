using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// For a flight that is nearly a vertical line (a drop), the part of the plot the path leaves empty shows each model's height
    /// against time instead: the same world y scale as the scene beside it, time across. Models that fall along the same line
    /// (and so hide each other in the scene) separate here, e.g. a speed-capped fixed-step drop landing later than the parabola.
    /// Sample i is at t = i·Δt, the last path point (the contact) at the predicted time.
    /// </summary>
    internal static class TimeChart
    {
        /// <summary>True when some model moved and the scene's content would fill less than a third of a full-width plot: then the plot is split.</summary>
        public static bool Wanted(List<ModelRun> runs, WorldBox frame, double plotWidth, double plotHeight)
        {
            bool moved = false;
            foreach (ModelRun run in runs) moved |= run.PathCount >= 2;
            if (!moved) return false;
            double scale = Math.Min(plotWidth / Math.Max(frame.Width, 1e-6), plotHeight / Math.Max(frame.Height, 1e-6));
            return frame.Width * scale < plotWidth / 3;
        }

        /// <summary>Draws the chart in the rectangle (pixels), sharing <paramref name="scene"/>'s vertical world-to-pixel mapping.</summary>
        public static void Paint(Svg svg, Viewport scene, List<ModelRun> runs, double left, double top, double width, double height, string clip)
        {
            double tMax = TimeSpan(runs);
            svg.Rect(left, top, width, height, "fill=\"#fbfbfd\"");
            double step = GridPainter.NiceStep(tMax, 6);
            int decimals = Math.Max(0, (int)-Math.Floor(Math.Log10(step) + 1e-9));
            foreach (double t in GridPainter.Ticks(0, tMax, step))
            {
                float x = (float)(left + t / tMax * width);
                svg.Raw("<line x1=\"" + Svg.N(x) + "\" y1=\"" + Svg.N(top) + "\" x2=\"" + Svg.N(x) + "\" y2=\"" + Svg.N(top + height) + "\" class=\"grid\"/>");
                svg.Text(x, top + height + 14, Svg.Label(t, decimals), "class=\"tick\" text-anchor=\"middle\"");
            }
            foreach (double y in GridPainter.Ticks(scene.MinY, scene.MaxY, GridPainter.StepOf(scene)))
            {
                float py = scene.PixelY(y);
                svg.Raw("<line x1=\"" + Svg.N(left) + "\" y1=\"" + Svg.N(py) + "\" x2=\"" + Svg.N(left + width) + "\" y2=\"" + Svg.N(py) + "\" class=\"grid\"/>");
            }
            svg.Text(left + width, top + height + 28, "t (s)", "class=\"tick\" text-anchor=\"end\"");
            svg.Raw("<clipPath id=\"" + clip + "\"><rect x=\"" + Svg.N(left) + "\" y=\"" + Svg.N(top) + "\" width=\"" + Svg.N(width)
                + "\" height=\"" + Svg.N(height) + "\"/></clipPath>");
            svg.Raw("<g clip-path=\"url(#" + clip + ")\">");
            var order = new[] { MotionModel.Analytic, MotionModel.Paper, MotionModel.FixedStep };
            foreach (MotionModel model in order)
                foreach (ModelRun run in runs)
                    if (run.Model == model) Curve(svg, scene, run, left, width, tMax);
            foreach (MotionModel model in order)
                foreach (ModelRun run in runs)
                    if (run.Model == model && run.Hit)
                    {
                        var p = new Vector2((float)(left + run.Result.Time / tMax * width), scene.PixelY(run.Result.CenterOfMass.Y));
                        svg.Circle(p, ModelStyle.RingRadius(model), "fill=\"none\" stroke=\"" + ModelStyle.Color(model) + "\" stroke-width=\"2\"");
                    }
            svg.Raw("</g>");
            svg.Rect(left, top, width, height, "fill=\"none\" stroke=\"#888\"");
            svg.Text(left + 8, top + 16, "height against time", "class=\"small\" fill=\"#555\"");
        }

        /// <summary>Every drawn point of every curve (pixels), so labels can keep off them.</summary>
        public static List<Vector2> Points(Viewport scene, List<ModelRun> runs, double left, double width)
        {
            var points = new List<Vector2>();
            double tMax = TimeSpan(runs);
            foreach (ModelRun run in runs) points.AddRange(Pixels(scene, run, left, width, tMax));
            return points;
        }

        static double TimeSpan(List<ModelRun> runs)
        {
            double tMax = 0;
            foreach (ModelRun run in runs)
                if (run.PathCount > 0) tMax = Math.Max(tMax, SampleTime(run, run.PathCount - 1));
            return tMax > 0 ? tMax * 1.08 : 1;
        }

        static Vector2[] Pixels(Viewport scene, ModelRun run, double left, double width, double tMax)
        {
            var pixels = new Vector2[run.PathCount];
            for (int i = 0; i < run.PathCount; i++)
                pixels[i] = new Vector2((float)(left + SampleTime(run, i) / tMax * width), scene.PixelY(run.Path[i].Y));
            return pixels;
        }

        static void Curve(Svg svg, Viewport scene, ModelRun run, double left, double width, double tMax)
        {
            if (run.PathCount < 1) return;
            Vector2[] pixels = Pixels(scene, run, left, width, tMax);
            svg.Poly(pixels, pixels.Length, false, ModelStyle.Stroke(run.Model));
            int samples = run.Hit ? pixels.Length - 1 : pixels.Length;
            for (int i = 0; i < samples; i++)
                svg.Circle(pixels[i], ModelStyle.DotRadius(run.Model), ModelStyle.Dot(run.Model));
        }

        static double SampleTime(ModelRun run, int i) =>
            run.Hit && i == run.PathCount - 1 ? run.Result.Time : i * (double)run.Step;
    }
}
