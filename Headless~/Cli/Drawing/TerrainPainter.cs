using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Draws the terrain: filled solids (box, circle, polygon) and edge chains as thick lines; a one-sided chain gets
    /// hatching on its solid side (the right of its direction of travel), which is the side a body cannot come from.
    /// Only what the view shows is written (<see cref="ViewClip"/>), and the drawn pixels are returned as
    /// <see cref="TerrainPixels"/> so labels and badges can keep off the terrain.
    /// </summary>
    internal static class TerrainPainter
    {
        const string k_Solid = "fill=\"#ddd0b3\" stroke=\"#5a4630\" stroke-width=\"1.5\" stroke-linejoin=\"round\"";
        const string k_Edge = "fill=\"none\" stroke=\"#5a4630\" stroke-width=\"3\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";

        const string k_Ghost = "fill=\"none\" stroke=\"#8a7456\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"";
        const string k_Later = "fill=\"none\" stroke=\"#8a7456\" stroke-width=\"1\" stroke-opacity=\"0.8\"";

        /// <summary>
        /// Draws every shape; a moving one (in <paramref name="poseTimes"/>, by terrain index) is drawn dashed where it starts,
        /// solid at its first pose time and as a thin outline at each later one, with an arrow along its centre's motion to the
        /// first pose, labelled with its velocities and that time.
        /// </summary>
        public static TerrainPixels Paint(Svg svg, Viewport view, Scenario scenario, Dictionary<int, List<float>> poseTimes)
        {
            var drawn = new TerrainPixels();
            for (int i = 0; i < scenario.Terrain.Count; i++)
            {
                TerrainSpec shape = scenario.Terrain[i];
                if (!poseTimes.TryGetValue(i, out List<float> times))
                {
                    PaintShape(svg, view, shape, k_Solid, k_Edge, drawn);
                    continue;
                }
                PaintShape(svg, view, shape, k_Ghost, k_Ghost, new TerrainPixels());
                for (int k = times.Count - 1; k >= 1; k--)
                    PaintShape(svg, view, MoverPoses.At(shape, times[k]), k_Later, k_Later, new TerrainPixels());
                TerrainPixels posed = new TerrainPixels();
                PaintShape(svg, view, MoverPoses.At(shape, times[0]), k_Solid, k_Edge, posed);
                drawn.Solids.AddRange(posed.Solids);
                drawn.Circles.AddRange(posed.Circles);
                drawn.Edges.AddRange(posed.Edges);
                Motion(svg, view, shape, times[0], Bottom(posed));
            }
            return drawn;
        }

        /// <summary>The lowest pixel row of what was drawn.</summary>
        static float Bottom(TerrainPixels pixels)
        {
            float bottom = float.NegativeInfinity;
            foreach (Vector2[] polygon in pixels.Solids) foreach (Vector2 p in polygon) bottom = Math.Max(bottom, p.Y);
            foreach (Vector2[] line in pixels.Edges) foreach (Vector2 p in line) bottom = Math.Max(bottom, p.Y);
            foreach (Vector3 c in pixels.Circles) bottom = Math.Max(bottom, c.Y + c.Z);
            return bottom;
        }

        /// <summary>An arrow from the mover's start centre to its drawn centre; the label goes under the drawn shape (pixel row <paramref name="bottom"/>).</summary>
        static void Motion(Svg svg, Viewport view, TerrainSpec start, float time, float bottom)
        {
            Vector2 from = view.ToPixel(start.Pivot), to = view.ToPixel(start.Pivot + start.Velocity * time);
            if (Vector2.Distance(from, to) >= 8f) svg.Arrow(from, to, "#8a4b00", 1.6);
            string text = (start.Velocity != Vector2.Zero ? "v " + Svg.Pair(start.Velocity, 2) + " m/s" : "")
                + (start.AngularVelocity != 0f ? (start.Velocity != Vector2.Zero ? ", " : "") + "\u03c9 " + Svg.Label(start.AngularVelocity, 1) + "\u00b0/s" : "")
                + " \u00b7 at t = " + Svg.Label(time, 3) + " s";
            float y = float.IsInfinity(bottom) ? to.Y + 16 : bottom + 14;
            svg.Text(to.X, y, text, "class=\"halo small\" text-anchor=\"middle\" fill=\"#8a4b00\"");
        }

        static void PaintShape(Svg svg, Viewport view, TerrainSpec shape, string solidStyle, string edgeStyle, TerrainPixels drawn)
        {
            switch (shape.Kind)
            {
                case TerrainKind.Circle:
                    Vector2 c = view.ToPixel(shape.Center);
                    double r = shape.Radius * view.Scale;
                    if (!IsNear(view, c, r)) break;
                    svg.Circle(c, r, solidStyle);
                    drawn.Circles.Add(new Vector3(c, (float)r));
                    break;
                case TerrainKind.Box:
                case TerrainKind.Polygon:
                    Vector2[] solid = ViewClip.Polygon(view, shape.Kind == TerrainKind.Box ? BoxCorners(shape) : shape.Points);
                    if (solid.Length == 0) break;
                    svg.Poly(solid, solid.Length, true, solidStyle);
                    drawn.Solids.Add(solid);
                    break;
                default:
                    foreach (Vector2[] piece in ViewClip.Polyline(view, shape.Points, false))
                    {
                        if (!shape.TwoSided && edgeStyle == k_Edge) Hatch(svg, piece);
                        svg.Poly(piece, piece.Length, false, edgeStyle);
                        drawn.Edges.Add(piece);
                    }
                    break;
            }
        }

        /// <summary>World corners of an oriented box: centre + R(angle)·(±w/2, ±h/2), counter-clockwise.</summary>
        public static Vector2[] BoxCorners(TerrainSpec box)
        {
            double a = box.Angle * Math.PI / 180;
            var u = new Vector2((float)Math.Cos(a), (float)Math.Sin(a)) * (box.Size.X / 2);
            var v = new Vector2((float)-Math.Sin(a), (float)Math.Cos(a)) * (box.Size.Y / 2);
            return new[] { box.Center - u - v, box.Center + u - v, box.Center + u + v, box.Center - u + v };
        }

        // A circle (pixels) whose box meets the view's box grown by its radius.
        static bool IsNear(Viewport view, Vector2 c, double r) =>
            c.X + r >= view.Left && c.X - r <= view.Left + view.Width && c.Y + r >= view.Top && c.Y - r <= view.Top + view.Height;

        // Ticks on the solid side: world right-of-travel (dy, −dx) is, in y-down pixels, (−ay, ax) for a pixel direction (ax, ay).
        static void Hatch(Svg svg, Vector2[] pixels)
        {
            for (int i = 1; i < pixels.Length; i++)
            {
                Vector2 a = pixels[i - 1], b = pixels[i];
                float length = Vector2.Distance(a, b);
                if (length < 1f) continue;
                Vector2 along = (b - a) / length;
                var back = new Vector2(-along.Y, along.X);
                Vector2 tick = (back * 0.8f - along * 0.6f) * 9f;
                for (float s = 5f; s < length; s += 9f)
                {
                    Vector2 p = a + along * s;
                    svg.Line(p, p + tick, "stroke=\"#8a7456\" stroke-width=\"1\"");
                }
            }
        }

        /// <summary>The world box of every terrain shape.</summary>
        public static WorldBox Bounds(Scenario scenario)
        {
            WorldBox box = WorldBox.Empty;
            foreach (TerrainSpec shape in scenario.Terrain)
            {
                if (shape.Kind == TerrainKind.Circle) box.Include(shape.Center, shape.Radius, shape.Radius);
                else foreach (Vector2 p in shape.Kind == TerrainKind.Box ? BoxCorners(shape) : shape.Points) box.Include(p);
            }
            return box;
        }

        /// <summary>
        /// The world box of the terrain inside <paramref name="near"/>: each shape's points in it, and where its edges cross it,
        /// so a long floor under the action counts only for the stretch near it.
        /// </summary>
        public static WorldBox BoundsWithin(Scenario scenario, WorldBox near)
        {
            WorldBox box = WorldBox.Empty;
            foreach (TerrainSpec shape in scenario.Terrain)
            {
                WorldBox own = WorldBox.Empty;
                if (shape.Kind == TerrainKind.Circle) own.Include(shape.Center, shape.Radius, shape.Radius);
                else foreach (Vector2 p in shape.Kind == TerrainKind.Box ? BoxCorners(shape) : shape.Points) own.Include(p);
                box.Include(own.Intersect(near));
            }
            return box;
        }
    }
}
