using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>Build-time checks of <see cref="ReferenceWorld"/> input; each returns null when fine, else the problem in words.</summary>
    internal static class ShapeValidation
    {
        /// <summary>Every point finite and within ±<see cref="ReferenceWorld.MaxCoordinate"/>.</summary>
        internal static string CheckPoints(ReadOnlySpan<Vector2> points, string what)
        {
            for (int i = 0; i < points.Length; i++)
            {
                if (!FiniteMath.IsWithin(points[i], ReferenceWorld.MaxCoordinate))
                    return $"{what} point {i} ({points[i].X}, {points[i].Y}) is not finite or lies beyond ±{ReferenceWorld.MaxCoordinate} world units.";
            }

            return null;
        }

        /// <summary>
        /// A convex polygon: no repeated consecutive vertex, non-zero area, every turn the same way (collinear vertices allowed)
        /// and a total turn of one revolution (which rejects star shapes such as a pentagram). Sets <paramref name="clockwise"/>.
        /// </summary>
        internal static string CheckConvex(ReadOnlySpan<Vector2> p, out bool clockwise)
        {
            clockwise = false;
            int n = p.Length;
            double area2 = 0.0, longest = 0.0;
            for (int i = 0; i < n; i++)
            {
                Vector2 a = p[i] - p[0], b = p[(i + 1) % n] - p[0];
                area2 += (double)a.X * b.Y - (double)a.Y * b.X;
                double len = Vector2.Distance(p[i], p[(i + 1) % n]);
                if (!(len > 0.0))
                    return $"Polygon vertices {i} and {(i + 1) % n} coincide.";

                longest = Math.Max(longest, len);
            }

            if (!(Math.Abs(area2) > 1e-6 * longest * longest))
                return "Polygon is degenerate: its vertices are (nearly) collinear, so it has no area.";

            clockwise = area2 < 0.0;
            double sign = clockwise ? -1.0 : 1.0, turning = 0.0;
            for (int i = 0; i < n; i++)
            {
                Vector2 e1 = p[i] - p[(i + n - 1) % n], e2 = p[(i + 1) % n] - p[i];
                double cross = sign * ((double)e1.X * e2.Y - (double)e1.Y * e2.X);
                double dot = (double)e1.X * e2.X + (double)e1.Y * e2.Y;
                double tolerance = 1e-6 * e1.Length() * e2.Length();
                if (cross < -tolerance || (cross <= tolerance && dot < 0.0))
                    return $"Polygon is not convex at vertex {i}.";

                turning += Math.Atan2(cross, dot);
            }

            return Math.Abs(turning - 2.0 * Math.PI) < 1e-3 ? null : "Polygon is not simple: its boundary winds around more than once.";
        }
    }
}
