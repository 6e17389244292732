using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Cuts world polylines down to what a <see cref="Viewport"/> shows, so a drawing's size follows the view, not the terrain:
    /// a 2.5-million-point chain drawn in a 10 m window writes only the pieces inside the window, thinned to about one point
    /// per pixel. Segments are clipped to the view (grown by a margin) with the Liang–Barsky parametric test: for
    /// p(t) = a + t·(b − a), each of the four edges bounds t from one side, and the segment is kept for t in [t0, t1] when t0 ≤ t1.
    /// </summary>
    internal static class ViewClip
    {
        /// <summary>Pixels: points closer than this to the last point written are skipped (they draw on the same pixel).</summary>
        const double k_MinPixelStep = 0.5;

        /// <summary>Pixels added around the view before clipping, so stroke caps and hatching at the edge stay whole.</summary>
        const double k_MarginPixels = 24;

        /// <summary>
        /// The visible pieces of the open polyline <paramref name="points"/> (world units) as pixel polylines of two or more
        /// points each; <paramref name="closed"/> also clips the closing segment (last to first point).
        /// </summary>
        public static List<Vector2[]> Polyline(Viewport view, Vector2[] points, bool closed)
        {
            var pieces = new List<Vector2[]>();
            var current = new List<Vector2>();
            double margin = k_MarginPixels / view.Scale;
            double minX = view.MinX - margin, maxX = view.MaxX + margin, minY = view.MinY - margin, maxY = view.MaxY + margin;
            int segments = closed ? points.Length : points.Length - 1;
            for (int i = 0; i < segments; i++)
            {
                Vector2 a = points[i], b = points[(i + 1) % points.Length];
                if (!Clip(a.X, a.Y, b.X, b.Y, minX, maxX, minY, maxY, out double t0, out double t1))
                {
                    Flush(pieces, current);
                    continue;
                }
                Vector2 p0 = Pixel(view, a, b, t0), p1 = Pixel(view, a, b, t1);
                if (t0 > 0) Flush(pieces, current); // the piece re-enters the view: start a new polyline
                if (current.Count == 0 || Vector2.Distance(current[current.Count - 1], p0) >= k_MinPixelStep) current.Add(p0);
                if (Vector2.Distance(current[current.Count - 1], p1) >= k_MinPixelStep || t1 < 1) current.Add(p1);
                if (t1 < 1) Flush(pieces, current); // it leaves the view
            }
            Flush(pieces, current);
            return pieces;
        }

        /// <summary>
        /// The visible part of the closed polygon <paramref name="points"/> (world units) as one pixel polygon (Sutherland–Hodgman:
        /// the polygon is cut by each edge of the grown view in turn), thinned as <see cref="Polyline"/>; empty when nothing shows.
        /// </summary>
        public static Vector2[] Polygon(Viewport view, Vector2[] points)
        {
            double margin = k_MarginPixels / view.Scale;
            var ring = new List<(double X, double Y)>(points.Length);
            foreach (Vector2 p in points) ring.Add((p.X, p.Y));
            ring = Cut(ring, p => p.X - (view.MinX - margin));
            ring = Cut(ring, p => view.MaxX + margin - p.X);
            ring = Cut(ring, p => p.Y - (view.MinY - margin));
            ring = Cut(ring, p => view.MaxY + margin - p.Y);
            var pixels = new List<Vector2>(ring.Count);
            foreach ((double X, double Y) p in ring)
            {
                var pixel = new Vector2(view.PixelX(p.X), view.PixelY(p.Y));
                if (pixels.Count == 0 || Vector2.Distance(pixels[pixels.Count - 1], pixel) >= k_MinPixelStep) pixels.Add(pixel);
            }
            return pixels.Count >= 3 ? pixels.ToArray() : Array.Empty<Vector2>();
        }

        // Keeps the part of the ring where inside(p) ≥ 0, adding the crossing point on each edge that changes side.
        static List<(double X, double Y)> Cut(List<(double X, double Y)> ring, Func<(double X, double Y), double> inside)
        {
            var result = new List<(double X, double Y)>(ring.Count + 4);
            for (int i = 0; i < ring.Count; i++)
            {
                (double X, double Y) a = ring[i], b = ring[(i + 1) % ring.Count];
                double da = inside(a), db = inside(b);
                if (da >= 0) result.Add(a);
                if ((da >= 0) != (db >= 0))
                {
                    double t = da / (da - db);
                    result.Add((a.X + t * (b.X - a.X), a.Y + t * (b.Y - a.Y)));
                }
            }
            return result;
        }

        /// <summary>Liang–Barsky: the parameter range [t0, t1] ⊂ [0, 1] of segment a→b inside the box; false when none is.</summary>
        static bool Clip(double ax, double ay, double bx, double by, double minX, double maxX, double minY, double maxY,
            out double t0, out double t1)
        {
            t0 = 0;
            t1 = 1;
            double dx = bx - ax, dy = by - ay;
            return Edge(-dx, ax - minX, ref t0, ref t1) && Edge(dx, maxX - ax, ref t0, ref t1)
                && Edge(-dy, ay - minY, ref t0, ref t1) && Edge(dy, maxY - ay, ref t0, ref t1);
        }

        // One edge: the inside is p·t ≤ q. p = 0 means parallel (inside iff q ≥ 0); otherwise t = q / p bounds t from above (p > 0) or below.
        static bool Edge(double p, double q, ref double t0, ref double t1)
        {
            if (p == 0) return q >= 0;
            double t = q / p;
            if (p < 0)
            {
                if (t > t1) return false;
                if (t > t0) t0 = t;
            }
            else
            {
                if (t < t0) return false;
                if (t < t1) t1 = t;
            }
            return true;
        }

        static Vector2 Pixel(Viewport view, Vector2 a, Vector2 b, double t) =>
            new Vector2(view.PixelX(a.X + t * ((double)b.X - a.X)), view.PixelY(a.Y + t * ((double)b.Y - a.Y)));

        static void Flush(List<Vector2[]> pieces, List<Vector2> current)
        {
            if (current.Count >= 2) pieces.Add(current.ToArray());
            current.Clear();
        }
    }
}
