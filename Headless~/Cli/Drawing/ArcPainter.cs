using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Draws what the core returned for each model: the path polyline with its sample points, the body outline at launch
    /// and at contact, the landing marker with the surface normal, and a label with the time to land and the step.
    /// </summary>
    internal static class ArcPainter
    {
        const float k_NormalPixels = 42f;

        public static void PaintPaths(Svg svg, Viewport view, List<ModelRun> runs)
        {
            foreach (ModelRun run in InDrawingOrder(runs))
            {
                if (run.PathCount < 1) continue;
                var pixels = new Vector2[run.PathCount];
                for (int i = 0; i < run.PathCount; i++) pixels[i] = view.ToPixel(run.Path[i]);
                foreach (Vector2[] piece in ViewClip.Polyline(view, Slice(run.Path, run.PathCount), false))
                    svg.Poly(piece, piece.Length, false, ModelStyle.Stroke(run.Model));
                // The last path point is the contact (or the last position searched), not a sample.
                int samples = run.Hit ? pixels.Length - 1 : pixels.Length;
                for (int i = 0; i < samples; i++)
                    if (view.Contains(pixels[i])) svg.Circle(pixels[i], ModelStyle.DotRadius(run.Model), ModelStyle.Dot(run.Model));
                if (run.Bounces != null) PaintBounces(svg, view, run);
            }
        }

        /// <summary>The flights after each bounce (the same line, lighter) and a small numbered ring at every later contact.</summary>
        static void PaintBounces(Svg svg, Viewport view, ModelRun run)
        {
            foreach (Vector2[] leg in run.Bounces.Legs)
                foreach (Vector2[] piece in ViewClip.Polyline(view, leg, false))
                    svg.Poly(piece, piece.Length, false, ModelStyle.Stroke(run.Model) + " stroke-opacity=\"0.75\"");
            for (int k = 1; k < run.Bounces.Result.Count; k++)
            {
                Vector2 p = view.ToPixel(run.Bounces.Contacts[k].Contact.Point);
                if (!view.Contains(p)) continue;
                svg.Circle(p, ModelStyle.RingRadius(run.Model) - 1, "fill=\"none\" stroke=\"" + ModelStyle.Color(run.Model) + "\" stroke-width=\"1.5\"");
                if (run.Model == MotionModel.FixedStep)
                    svg.Text(p.X, p.Y + 20, (k + 1).ToString(System.Globalization.CultureInfo.InvariantCulture),
                        "class=\"halo small bold\" text-anchor=\"middle\" fill=\"" + ModelStyle.Color(run.Model) + "\"");
            }
        }

        /// <summary>The body at launch, its velocity arrow and speed label; returns the label's pixel rectangle (x, y, width, height), empty without one.</summary>
        public static Vector4 PaintLaunch(Svg svg, Viewport view, Scenario scenario)
        {
            Vector4 label = Vector4.Zero;
            Vector2 start = view.ToPixel(scenario.Body.Position);
            Body(svg, view, scenario.Body.Shape, scenario.Body.Position, "fill=\"none\" stroke=\"#333\" stroke-width=\"1.2\" stroke-dasharray=\"4 3\"");
            Vector2 v = scenario.Body.Velocity;
            if (v.Length() > 0)
            {
                Vector2 d = Viewport.Direction(v);
                svg.Arrow(start, start + d * 46f, "#333", 1.6);
                // The speed label sits behind the launch point, opposite the velocity arrow.
                Vector2 at = start - d * 14f + new Vector2(0, 4);
                string anchor = d.X > 0.3f ? "end" : d.X < -0.3f ? "start" : "middle";
                if (Math.Abs(d.X) <= 0.3f) at.Y += d.Y < 0 ? 8f : -8f;
                string text = "v\u2080 " + Svg.Label(v.Length(), 2) + " m/s";
                svg.Text(at.X, at.Y, text, "class=\"halo small\" text-anchor=\"" + anchor + "\"");
                float width = text.Length * 6.4f; // 11.5 px DejaVu Sans
                float left = anchor == "end" ? at.X - width : anchor == "start" ? at.X : at.X - width / 2;
                label = new Vector4(left, at.Y - 11, width, 14);
            }
            svg.Circle(start, 3.5, "fill=\"#333\"");
            return label;
        }

        /// <summary>
        /// Body outlines at contact, landing markers and normals (the labels are <see cref="Labels"/>). Contact rings nest (fixed-step smallest, drawn last) so
        /// coinciding contacts all stay visible; coinciding normals are drawn once.
        /// </summary>
        public static void PaintContacts(Svg svg, Viewport view, Scenario scenario, List<ModelRun> runs)
        {
            var normals = new List<(Vector2 Point, Vector2 Normal)>();
            foreach (ModelRun run in InDrawingOrder(runs))
            {
                if (!run.Hit) continue;
                string color = ModelStyle.Color(run.Model);
                Body(svg, view, scenario.Body.Shape, run.Result.CenterOfMass, "fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.3\"");
                Vector2 p = view.ToPixel(run.Result.Point), n = Viewport.Direction(run.Result.Normal);
                bool seen = false;
                foreach ((Vector2 Point, Vector2 Normal) o in normals)
                    seen |= Vector2.Distance(o.Point, p) < 4f && Vector2.Dot(o.Normal, n) > 0.999f;
                if (!seen) normals.Add((p, n));
            }
            foreach ((Vector2 p, Vector2 n) in normals)
                Normal(svg, p, n);
            foreach (ModelRun run in InDrawingOrder(runs))
            {
                if (!run.Hit) continue;
                svg.Circle(view.ToPixel(run.Result.Point), ModelStyle.RingRadius(run.Model),
                    "fill=\"none\" stroke=\"" + ModelStyle.Color(run.Model) + "\" stroke-width=\"2\"");
            }
        }

        /// <summary>
        /// A surface normal at contact <paramref name="p"/> (pixels): a dark arrow with a white halo, a short stroke along the surface
        /// and a right-angle mark between them, so it reads as perpendicular to the surface even where the arc arrives along it.
        /// </summary>
        static void Normal(Svg svg, Vector2 p, Vector2 n)
        {
            var along = new Vector2(-n.Y, n.X);
            svg.Line(p - along * 16f, p + along * 16f, "stroke=\"#333\" stroke-width=\"1.4\"");
            svg.Poly(new[] { p + along * 7f, p + along * 7f + n * 7f, p + n * 7f }, 3, false, "fill=\"none\" stroke=\"#333\" stroke-width=\"1\"");
            svg.Line(p, p + n * (k_NormalPixels - 6f), "stroke=\"#fff\" stroke-width=\"5\" stroke-opacity=\"0.9\"");
            svg.Arrow(p, p + n * k_NormalPixels, "#333", 1.8);
        }

        /// <summary>Analytic first, then paper on it (their samples coincide at equal steps), the default fixed-step model on top.</summary>
        static IEnumerable<ModelRun> InDrawingOrder(List<ModelRun> runs)
        {
            foreach (MotionModel model in new[] { MotionModel.Analytic, MotionModel.Paper, MotionModel.FixedStep })
                foreach (ModelRun run in runs)
                    if (run.Model == model) yield return run;
        }

        static Vector2[] Slice(Vector2[] points, int count)
        {
            if (count == points.Length) return points;
            var slice = new Vector2[count];
            Array.Copy(points, slice, count);
            return slice;
        }

        /// <summary>
        /// Time-to-land labels: runs landing within 60 px of each other share one block of lines, placed beyond the tip of
        /// the normal arrow and to the side away from the incoming arc, kept inside <paramref name="area"/> (pixel x, y, width,
        /// height) and off earlier blocks, <paramref name="obstacles"/> (pixel rectangles), the drawn <paramref name="terrain"/>, the
        /// paths and the <paramref name="avoid"/> points, with a leader line.
        /// </summary>
        public static void Labels(Svg svg, Viewport view, List<ModelRun> runs, List<Vector4> obstacles, TerrainPixels terrain,
            Vector4 area, List<Vector2> avoid)
        {
            var pathPixels = new List<Vector2>(avoid);
            foreach (ModelRun run in runs)
            {
                for (int i = 0; i < run.PathCount; i++) pathPixels.Add(view.ToPixel(run.Path[i]));
                if (run.Bounces != null)
                    foreach (Vector2[] leg in run.Bounces.Legs)
                        for (int i = 0; i < leg.Length; i++) pathPixels.Add(view.ToPixel(leg[i]));
                if (!run.Hit) continue;
                Vector2 p = view.ToPixel(run.Result.Point), n = Viewport.Direction(run.Result.Normal);
                for (float d = 0; d <= k_NormalPixels; d += 6f) pathPixels.Add(p + n * d); // keep the normal arrow visible
            }
            var blocks = new List<LabelBlock>();
            foreach (ModelRun run in runs)
            {
                if (!run.Hit) continue;
                Vector2 p = view.ToPixel(run.Result.Point);
                LabelBlock block = null;
                foreach (LabelBlock b in blocks)
                    if (Vector2.Distance(b.Contact, p) < 60f) block = b;
                if (block == null)
                {
                    block = new LabelBlock { Contact = p, Normal = Viewport.Direction(run.Result.Normal) };
                    Vector2 side = new Vector2(-block.Normal.Y, block.Normal.X);
                    if (Vector2.Dot(side, Viewport.Direction(run.Result.ImpactVelocity)) < 0) side = -side;
                    block.Side = side;
                    blocks.Add(block);
                }
                block.Runs.Add(run);
            }
            var placed = new List<LabelBlock>();
            foreach (LabelBlock block in blocks)
            {
                block.Place(area, placed, pathPixels, obstacles, terrain);
                placed.Add(block);
                svg.Line(block.Contact, block.NearestEdgePoint(block.Contact), "stroke=\"#999\" stroke-width=\"0.8\"");
                svg.Rect(block.Left - 3, block.Top - 2, block.Width + 6, block.Height + 4, "fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#ccc\" rx=\"3\"");
                for (int i = 0; i < block.Runs.Count; i++)
                {
                    ModelRun run = block.Runs[i];
                    svg.Text(block.Left, block.Top + LabelBlock.LineHeight * (i + 1) - 3.5, LabelBlock.Text(run),
                        "class=\"small bold\" fill=\"" + ModelStyle.Color(run.Model) + "\"");
                }
            }
        }

        /// <summary>The body's probe shape centred on a world position (nothing for a point body).</summary>
        public static void Body(Svg svg, Viewport view, ProbeShape shape, Vector2 centre, string attributes)
        {
            Vector2 c = view.ToPixel(centre);
            double s = view.Scale;
            switch (shape.Kind)
            {
                case CastShape.Circle:
                    svg.Circle(c, shape.Radius * s, attributes);
                    break;
                case CastShape.Box:
                    svg.Rect(c.X - shape.Size.X * s / 2, c.Y - shape.Size.Y * s / 2, shape.Size.X * s, shape.Size.Y * s, attributes);
                    break;
                case CastShape.Capsule:
                    double r = Math.Min(shape.Size.X, shape.Size.Y) * s / 2;
                    svg.Rect(c.X - shape.Size.X * s / 2, c.Y - shape.Size.Y * s / 2, shape.Size.X * s, shape.Size.Y * s,
                        "rx=\"" + Svg.N(r) + "\" " + attributes);
                    break;
            }
        }

        /// <summary>Half extents of the body (world units), for framing the view.</summary>
        public static Vector2 HalfExtents(ProbeShape shape) =>
            shape.Kind == CastShape.Circle ? new Vector2(shape.Radius, shape.Radius)
            : shape.Kind == CastShape.Ray ? Vector2.Zero : shape.Size / 2;
    }
}
