using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>Draws one scenario panel: title, framed plot (grid, terrain, arcs, contacts, gravity) and legend.</summary>
    internal static class PanelRenderer
    {
        public const double Width = 820;
        public const double Height = 556;
        const double k_PlotLeft = 58, k_PlotTop = 62, k_PlotWidth = 740, k_PlotHeight = 370;

        /// <summary>Pixels: the scene's width when a drop shares the plot with its <see cref="TimeChart"/>, and the gap between them.</summary>
        const double k_DropSceneWidth = 330, k_ChartGap = 14;

        public static void Paint(Svg svg, ScenePanel panel, double x, double y, int id)
        {
            svg.Raw("<g transform=\"translate(" + Svg.N(x) + "," + Svg.N(y) + ")\" class=\"panel\">");
            svg.Rect(0.5, 0.5, Width - 1, Height - 1, "fill=\"#fff\" stroke=\"#d0d0d0\"");
            ScenarioEntry entry = panel.Entry;
            string title = entry.Name ?? "scenarios[" + entry.Index + "]";
            svg.Text(16, 26, title, "class=\"title\"");
            if (!entry.IsValid)
            {
                svg.Text(16, 50, "rejected:", "class=\"legend bold\" fill=\"#b00020\"");
                int row = 0;
                foreach (string line in Wrap(entry.Error, 110))
                    svg.Text(16, 72 + 18 * row++, line, "class=\"legend\" fill=\"#b00020\"");
                svg.Raw("</g>");
                return;
            }
            Scenario s = entry.Scenario;
            svg.Text(16, 46, Subtitle(s), "class=\"small\" fill=\"#555\"");
            // A drop (nearly a vertical line) gets a narrow scene and, beside it, each model's height against time.
            WorldBox focus = Focus(panel), frame = Frame(panel.Entry.Scenario, focus);
            bool chart = TimeChart.Wanted(panel.Runs, focus, k_PlotWidth, k_PlotHeight);
            double sceneWidth = chart ? k_DropSceneWidth : k_PlotWidth;
            var view = new Viewport(frame, k_PlotLeft, k_PlotTop, sceneWidth, k_PlotHeight);
            string clip = "plot" + id;
            svg.Raw("<clipPath id=\"" + clip + "\"><rect x=\"" + Svg.N(k_PlotLeft) + "\" y=\"" + Svg.N(k_PlotTop) + "\" width=\""
                + Svg.N(sceneWidth) + "\" height=\"" + Svg.N(k_PlotHeight) + "\"/></clipPath>");
            svg.Rect(k_PlotLeft, k_PlotTop, sceneWidth, k_PlotHeight, "fill=\"#fbfbfd\"");
            if (chart)
                TimeChart.Paint(svg, view, panel.Runs, k_PlotLeft + sceneWidth + k_ChartGap, k_PlotTop,
                    k_PlotWidth - sceneWidth - k_ChartGap, k_PlotHeight, "time" + id);
            GridPainter.Paint(svg, view);
            svg.Raw("<g clip-path=\"url(#" + clip + ")\">");
            TerrainPixels terrain = TerrainPainter.Paint(svg, view, s, MoverPoses.Times(panel));
            ArcPainter.PaintPaths(svg, view, panel.Runs);
            PlanPainter.Paint(svg, view, s, panel.Runs);
            Vector4 speedLabel = ArcPainter.PaintLaunch(svg, view, s);
            Vector2 badge = GravityCorner(view, panel, terrain);
            ArcPainter.PaintContacts(svg, view, s, panel.Runs);
            svg.Raw("</g>");
            svg.Rect(k_PlotLeft, k_PlotTop, sceneWidth, k_PlotHeight, "fill=\"none\" stroke=\"#888\"");
            // Labels may use the whole plot: beside a drop they can sit over the time chart's empty corner.
            var obstacles = new List<Vector4> { new Vector4(badge.X - 30, badge.Y - 30, 60f, 84f), speedLabel };
            var area = new Vector4((float)k_PlotLeft, (float)k_PlotTop, (float)(chart ? k_PlotWidth : sceneWidth), (float)k_PlotHeight);
            List<Vector2> avoid = chart
                ? TimeChart.Points(view, panel.Runs, k_PlotLeft + sceneWidth + k_ChartGap, k_PlotWidth - sceneWidth - k_ChartGap)
                : new List<Vector2>();
            if (chart) obstacles.Add(new Vector4((float)(k_PlotLeft + sceneWidth + k_ChartGap), (float)k_PlotTop, 140f, 24f)); // its title
            ArcPainter.Labels(svg, view, panel.Runs, obstacles, terrain, area, avoid);
            Gravity(svg, s, badge);
            LegendPainter.Paint(svg, 20, k_PlotTop + k_PlotHeight + 44, panel.Runs);
            string outline = s.Body.Shape.Kind == CastShape.Ray ? "" : " Dashed outline: body at launch; solid: at contact.";
            svg.Text(20, k_PlotTop + k_PlotHeight + 44 + 3 * LegendPainter.RowHeight + 4,
                "Dots: samples (fixed-step: physics steps). Rings: contacts, arrows: surface normals." + outline, "class=\"tick\"");
            svg.Raw("</g>");
        }

        static string Subtitle(Scenario s)
        {
            string shape = s.Body.Shape.Kind == CastShape.Ray ? "point body"
                : s.Body.Shape.Kind == CastShape.Circle ? "circle body r " + Svg.Label(s.Body.Shape.Radius, 2)
                : s.Body.Shape.Kind.ToString().ToLowerInvariant() + " body " + Svg.Label(s.Body.Shape.Size.X, 2) + "\u00d7" + Svg.Label(s.Body.Shape.Size.Y, 2);
            string text = "launch " + Svg.Pair(s.Body.Position, 2) + " m, " + (s.Target != null ? "planned " : "") + "v " + Svg.Pair(s.Body.Velocity, 2) + " m/s \u00b7 g "
                + Svg.Pair(s.Gravity * s.Body.GravityScale, 2) + " m/s\u00b2 \u00b7 " + shape;
            if (s.Body.LinearDamping > 0) text += " \u00b7 damping " + Svg.Label(s.Body.LinearDamping, 2);
            if (s.Target != null) text += " \u00b7 " + PlanPainter.Describe(s.Target);
            if (s.Bounces > 0) text += " \u00b7 up to " + s.Bounces + (s.Bounces == 1 ? " bounce" : " bounces");
            return s.Target != null ? text : text + " \u00b7 contact offset " + Svg.Label(s.ContactOffset, 3);
        }

        /// <summary>Everything the body did: launch, every path point, contacts and the body outline at each.</summary>
        static WorldBox Focus(ScenePanel panel)
        {
            Scenario s = panel.Entry.Scenario;
            Vector2 half = ArcPainter.HalfExtents(s.Body.Shape);
            WorldBox focus = WorldBox.Empty;
            focus.Include(s.Body.Position, half.X, half.Y);
            foreach (ModelRun run in panel.Runs)
            {
                for (int i = 0; i < run.PathCount; i++) focus.Include(run.Path[i]);
                if (run.Bounces != null)
                    foreach (Vector2[] leg in run.Bounces.Legs)
                        foreach (Vector2 p in leg) focus.Include(p);
                if (run.BlockedPath != null)
                    foreach (Vector2 p in run.BlockedPath) focus.Include(p);
                if (s.Target != null) focus.Include(s.Target.Point);
                if (!run.Hit) continue;
                focus.Include(run.Result.Point);
                focus.Include(run.Result.CenterOfMass, half.X, half.Y);
            }
            return focus;
        }

        /// <summary>The world window: the <paramref name="focus"/> with a margin, plus nearby terrain (not terrain far beyond the action).</summary>
        static WorldBox Frame(Scenario s, WorldBox focus)
        {
            double size = Math.Max(Math.Max(focus.Width, focus.Height), 2.0);
            WorldBox view = focus.Grown(0.08 * size + 0.3);
            view.Include(TerrainPainter.BoundsWithin(s, focus.Grown(0.75 * size)));
            // Terrain included above may end on the window's edge: a margin keeps a floor or ceiling inside the frame.
            return view.Grown(0.04 * Math.Max(view.Width, view.Height));
        }

        /// <summary>
        /// The centre (pixels) of the gravity badge: the plot corner whose badge area covers the least terrain and fewest path
        /// points, top right first.
        /// </summary>
        static Vector2 GravityCorner(Viewport view, ScenePanel panel, TerrainPixels terrain)
        {
            float left = (float)(view.Left + 34), right = (float)(view.Left + view.Width - 34);
            float top = (float)(view.Top + 34), bottom = (float)(view.Top + view.Height - 56);
            Vector2 best = new Vector2(right, top);
            float bestScore = float.PositiveInfinity;
            foreach (Vector2 c in new[] { new Vector2(right, top), new Vector2(left, top), new Vector2(right, bottom), new Vector2(left, bottom) })
            {
                float score = 10 * terrain.Covered(c.X - 30, c.Y - 30, 60, 84) + (c.X == left ? 1 : 0) + (c.Y == bottom ? 2 : 0);
                foreach (ModelRun run in panel.Runs)
                    for (int i = 0; i < run.PathCount; i++)
                    {
                        Vector2 p = view.ToPixel(run.Path[i]);
                        if (Math.Abs(p.X - c.X) < 34 && p.Y > c.Y - 34 && p.Y < c.Y + 54) score += 3;
                    }
                if (score < bestScore)
                {
                    bestScore = score;
                    best = c;
                }
            }
            return best;
        }

        /// <summary>A gravity arrow in a badge centred at <paramref name="centre"/> (pixels), its magnitude under it.</summary>
        static void Gravity(Svg svg, Scenario s, Vector2 centre)
        {
            Vector2 g = s.Gravity * s.Body.GravityScale;
            svg.Circle(centre, 26, "fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#bbb\"");
            if (g.Length() > 0)
            {
                Vector2 d = Viewport.Direction(g) * 17f;
                svg.Arrow(centre - d, centre + d, "#444", 2);
            }
            svg.Text(centre.X, centre.Y + 42, "g " + Svg.Label(g.Length(), 2), "class=\"small\" text-anchor=\"middle\" fill=\"#444\"");
        }

        static List<string> Wrap(string text, int width)
        {
            var lines = new List<string>();
            while (text.Length > width)
            {
                int cut = text.LastIndexOf(' ', width);
                if (cut <= 0) cut = width;
                lines.Add(text.Substring(0, cut));
                text = text.Substring(cut).TrimStart();
            }
            lines.Add(text);
            return lines;
        }
    }
}
