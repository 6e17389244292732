using System;
using System.Numerics;

namespace Touchdown.Tests.Casting
{
    /// <summary>
    /// Test-side convex shape: 1 point, a segment or a convex polygon (any winding), grown by a radius, in double precision,
    /// with a separating-axis overlap test and vertex/edge distances written here, independently of the caster.
    /// </summary>
    internal sealed class ConvexProxy
    {
        private readonly double[] m_X;
        private readonly double[] m_Y;

        internal ConvexProxy(double radius, params Vector2[] points)
        {
            Radius = radius;
            m_X = new double[points.Length];
            m_Y = new double[points.Length];
            for (int i = 0; i < points.Length; i++)
            {
                m_X[i] = points[i].X;
                m_Y[i] = points[i].Y;
            }
        }

        internal double Radius { get; }

        internal int Count => m_X.Length;

        /// <summary>The probe body at <paramref name="c"/>, grown by <paramref name="inflation"/>.</summary>
        internal static ConvexProxy Probe(ProbeShape probe, Vector2 c, float inflation)
        {
            float hx = 0.5f * probe.Size.X, hy = 0.5f * probe.Size.Y;
            switch (probe.Kind)
            {
                case CastShape.Circle:
                    return new ConvexProxy(probe.Radius + inflation, c);
                case CastShape.Box:
                    return new ConvexProxy(inflation, c + new Vector2(-hx, -hy), c + new Vector2(hx, -hy), c + new Vector2(hx, hy), c + new Vector2(-hx, hy));
                case CastShape.Capsule:
                    float a = Math.Max(0f, hy - hx);
                    return new ConvexProxy(hx + inflation, c + new Vector2(0f, -a), c + new Vector2(0f, a));
                default:
                    return new ConvexProxy(inflation, c);
            }
        }

        /// <summary>Oriented box corners from centre, size and angle.</summary>
        internal static ConvexProxy Box(Vector2 centre, Vector2 size, double degrees)
        {
            double c = Math.Cos(degrees * Math.PI / 180.0), s = Math.Sin(degrees * Math.PI / 180.0);
            var corners = new Vector2[4];
            int k = 0;
            foreach (var (u, v) in new[] { (-1, -1), (1, -1), (1, 1), (-1, 1) })
            {
                double lx = 0.5 * size.X * u, ly = 0.5 * size.Y * v;
                corners[k++] = new Vector2((float)(centre.X + c * lx - s * ly), (float)(centre.Y + s * lx + c * ly));
            }

            return new ConvexProxy(0.0, corners);
        }

        /// <summary>Gap between the two rounded shapes: negative when they overlap by more than their radii allow.</summary>
        internal static double Gap(ConvexProxy a, ConvexProxy b) => CoreDistance(a, b) - a.Radius - b.Radius;

        /// <summary>Distance from a point to this shape's rounded surface (0 on it).</summary>
        internal double SurfaceDistance(Vector2 p) => Math.Abs(CoreDistance(this, new ConvexProxy(0.0, p)) - Radius);

        private static double CoreDistance(ConvexProxy a, ConvexProxy b)
        {
            if (Overlap(a, b))
            {
                return 0.0;
            }

            double best = double.PositiveInfinity;
            for (int i = 0; i < a.Count; i++)
            {
                best = Math.Min(best, b.PointDistance(a.m_X[i], a.m_Y[i]));
            }

            for (int i = 0; i < b.Count; i++)
            {
                best = Math.Min(best, a.PointDistance(b.m_X[i], b.m_Y[i]));
            }

            return best;
        }

        // Distance from (px, py) to the core's vertices and edges (its boundary; interior points are caught by Overlap).
        private double PointDistance(double px, double py)
        {
            double best = double.PositiveInfinity;
            int edges = Count == 1 ? 0 : Count == 2 ? 1 : Count;
            for (int i = 0; i < Count; i++)
            {
                best = Math.Min(best, Math.Sqrt((px - m_X[i]) * (px - m_X[i]) + (py - m_Y[i]) * (py - m_Y[i])));
            }

            for (int i = 0; i < edges; i++)
            {
                int j = (i + 1) % Count;
                double ex = m_X[j] - m_X[i], ey = m_Y[j] - m_Y[i];
                double u = Math.Clamp(((px - m_X[i]) * ex + (py - m_Y[i]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
                double qx = m_X[i] + u * ex - px, qy = m_Y[i] + u * ey - py;
                best = Math.Min(best, Math.Sqrt(qx * qx + qy * qy));
            }

            return best;
        }

        // Separating axes: every edge normal of both, plus a segment's own direction (needed when a shape is flat).
        private static bool Overlap(ConvexProxy a, ConvexProxy b)
        {
            if (a.Count == 1 && b.Count == 1)
            {
                return a.m_X[0] == b.m_X[0] && a.m_Y[0] == b.m_Y[0];
            }

            return !a.HasSeparatingAxis(a, b) && !b.HasSeparatingAxis(a, b);
        }

        private bool HasSeparatingAxis(ConvexProxy a, ConvexProxy b)
        {
            int edges = Count == 1 ? 0 : Count == 2 ? 1 : Count;
            for (int i = 0; i < edges; i++)
            {
                int j = (i + 1) % Count;
                double ex = m_X[j] - m_X[i], ey = m_Y[j] - m_Y[i];
                if (Separates(a, b, -ey, ex) || (Count == 2 && Separates(a, b, ex, ey)))
                {
                    return true;
                }
            }

            return false;
        }

        private static bool Separates(ConvexProxy a, ConvexProxy b, double ax, double ay)
        {
            a.Project(ax, ay, out double aLo, out double aHi);
            b.Project(ax, ay, out double bLo, out double bHi);
            return aHi < bLo || bHi < aLo;
        }

        private void Project(double ax, double ay, out double lo, out double hi)
        {
            lo = double.PositiveInfinity;
            hi = double.NegativeInfinity;
            for (int i = 0; i < Count; i++)
            {
                double p = m_X[i] * ax + m_Y[i] * ay;
                lo = Math.Min(lo, p);
                hi = Math.Max(hi, p);
            }
        }
    }
}
