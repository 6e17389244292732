using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// Independent ground truth over plain segments, in double precision: the first time a parabola crosses a segment,
    /// and the first time a point swept along a straight step comes within a skin radius of one. Candidate segments are found
    /// by their x-range (sorted by min x, binary search), not by the package's bounding-volume hierarchy.
    /// </summary>
    public sealed class TruthTerrain
    {
        struct Segment
        {
            public double Ax, Ay, Bx, By, MinX;
            public int Id;
        }

        struct Solid
        {
            public double MinX, MinY, MaxX, MaxY;
            public int Id;
        }

        readonly List<Segment> m_Adding = new List<Segment>();
        readonly List<Solid> m_Solids = new List<Solid>();
        Segment[] m_Segments = Array.Empty<Segment>();
        double m_MaxWidth;

        /// <summary>Adds the segment <paramref name="a"/>–<paramref name="b"/> with the surface id of its shape.</summary>
        /// <param name="a">One end (world units).</param>
        /// <param name="b">Other end (world units).</param>
        /// <param name="surfaceId">The reference world's id of the shape.</param>
        public void Add(Vector2 a, Vector2 b, int surfaceId) =>
            m_Adding.Add(new Segment { Ax = a.X, Ay = a.Y, Bx = b.X, By = b.Y, MinX = Math.Min(a.X, b.X), Id = surfaceId });

        /// <summary>
        /// Marks the axis-aligned box <paramref name="min"/>–<paramref name="max"/> as solid (its sides are added with
        /// <see cref="Add"/> as well): a pose inside it is within reach of the shape (<see cref="WithinReach"/>).
        /// </summary>
        /// <param name="min">Lower-left corner (world units).</param>
        /// <param name="max">Upper-right corner (world units).</param>
        /// <param name="surfaceId">The reference world's id of the shape.</param>
        public void AddSolidBox(Vector2 min, Vector2 max, int surfaceId) =>
            m_Solids.Add(new Solid { MinX = min.X, MinY = min.Y, MaxX = max.X, MaxY = max.Y, Id = surfaceId });

        /// <summary>Sorts the segments for the x-range search.</summary>
        public void Seal()
        {
            m_Segments = m_Adding.ToArray();
            Array.Sort(m_Segments, (l, r) => l.MinX.CompareTo(r.MinX));
            m_MaxWidth = 0.0;
            foreach (Segment s in m_Segments)
                m_MaxWidth = Math.Max(m_MaxWidth, Math.Max(s.Ax, s.Bx) - s.MinX);
        }

        /// <summary>
        /// First t in (0, <paramref name="maxTime"/>] at which p0 + v0·t + g·t²/2 crosses a segment: per segment the line
        /// equation n·(p(t) − a) = 0 is a quadratic in t; a root counts when the point lies between the segment's ends.
        /// The flight is scanned in 50 ms windows so each window only tests the segments under its x-range.
        /// </summary>
        /// <param name="p0">Launch position.</param>
        /// <param name="v0">Launch velocity.</param>
        /// <param name="g">Gravity.</param>
        /// <param name="maxTime">Longest flight searched (s).</param>
        /// <returns>The contact, or <see cref="TruthHit.None"/>.</returns>
        public TruthHit FirstParabolaHit(Vector2d p0, Vector2d v0, Vector2d g, double maxTime)
        {
            const double window = 0.05;
            for (double t0 = 0.0; t0 < maxTime; t0 += window)
            {
                double t1 = Math.Min(t0 + window, maxTime);
                double xa = p0.X + v0.X * t0 + 0.5 * g.X * t0 * t0, xb = p0.X + v0.X * t1 + 0.5 * g.X * t1 * t1;
                double lo = Math.Min(xa, xb), hi = Math.Max(xa, xb);
                double apex = g.X != 0.0 ? -v0.X / g.X : double.NaN;
                if (apex > t0 && apex < t1)
                {
                    double xm = p0.X + v0.X * apex + 0.5 * g.X * apex * apex;
                    lo = Math.Min(lo, xm);
                    hi = Math.Max(hi, xm);
                }

                double best = double.PositiveInfinity;
                int bestId = 0;
                for (int k = First(lo); k < m_Segments.Length && m_Segments[k].MinX <= hi; k++)
                {
                    Segment s = m_Segments[k];
                    double ex = s.Bx - s.Ax, ey = s.By - s.Ay;
                    double nx = -ey, ny = ex;
                    Quadratic.Roots(0.5 * (nx * g.X + ny * g.Y), nx * v0.X + ny * v0.Y, nx * (p0.X - s.Ax) + ny * (p0.Y - s.Ay), out double r0, out double r1);
                    for (int j = 0; j < 2; j++)
                    {
                        double t = j == 0 ? r0 : r1;
                        if (!(t > Math.Max(t0, 1e-9) && t <= t1 && t < best))
                            continue;
                        double px = p0.X + v0.X * t + 0.5 * g.X * t * t - s.Ax, py = p0.Y + v0.Y * t + 0.5 * g.Y * t * t - s.Ay;
                        double u = (px * ex + py * ey) / (ex * ex + ey * ey);
                        if (u >= 0.0 && u <= 1.0)
                        {
                            best = t;
                            bestId = s.Id;
                        }
                    }
                }
                if (bestId != 0)
                    return new TruthHit(best, p0.X + v0.X * best + 0.5 * g.X * best * best, p0.Y + v0.Y * best + 0.5 * g.Y * best * best, bestId, 0);
            }
            return TruthHit.None;
        }

        /// <summary>
        /// First fraction s in [0, 1] at which the point a + s·(b − a) comes within <paramref name="radius"/> of a segment,
        /// i.e. enters the capsule around it: either the segment's line offset by the radius on the point's side (with the
        /// foot of the contact between the ends) or the circle of that radius around an end. A start already within reach
        /// is not reported (every launch here starts clear, and a step never starts where the previous one would have hit).
        /// </summary>
        /// <param name="a">Step start.</param>
        /// <param name="b">Step end.</param>
        /// <param name="radius">Skin radius (world units, ≥ 0).</param>
        /// <param name="fraction">Fraction of the step at contact.</param>
        /// <param name="surfaceId">Surface id hit.</param>
        /// <returns>True when something is reached during the step.</returns>
        public bool FirstSweepHit(Vector2d a, Vector2d b, double radius, out double fraction, out int surfaceId) =>
            FirstSweepHit(a, b, radius, out fraction, out surfaceId, out _);

        /// <summary><see cref="FirstSweepHit(Vector2d, Vector2d, double, out double, out int)"/> that also names the segment (an index, −1 for none).</summary>
        /// <param name="a">Step start.</param>
        /// <param name="b">Step end.</param>
        /// <param name="radius">Skin radius (world units, ≥ 0).</param>
        /// <param name="fraction">Fraction of the step at contact.</param>
        /// <param name="surfaceId">Surface id hit.</param>
        /// <param name="segment">Index of the segment hit.</param>
        /// <returns>True when something is reached during the step.</returns>
        public bool FirstSweepHit(Vector2d a, Vector2d b, double radius, out double fraction, out int surfaceId, out int segment)
        {
            double dx = b.X - a.X, dy = b.Y - a.Y;
            double lo = Math.Min(a.X, b.X) - radius, hi = Math.Max(a.X, b.X) + radius;
            fraction = double.PositiveInfinity;
            surfaceId = 0;
            segment = -1;
            for (int k = First(lo); k < m_Segments.Length && m_Segments[k].MinX <= hi; k++)
            {
                double s = CapsuleEntry(a.X, a.Y, dx, dy, m_Segments[k], radius);
                if (s < fraction)
                {
                    fraction = s;
                    surfaceId = m_Segments[k].Id;
                    segment = k;
                }
            }
            return surfaceId != 0;
        }

        /// <summary>
        /// True when the point <paramref name="p"/> lies inside a solid box or within <paramref name="radius"/> of a segment
        /// (distance to its closest point, ends included); <paramref name="surfaceId"/> is that box's, or the nearest such
        /// segment's.
        /// </summary>
        /// <param name="p">The point.</param>
        /// <param name="radius">Reach (world units, ≥ 0).</param>
        /// <param name="surfaceId">Surface id of the nearest segment within reach; 0 for none.</param>
        /// <returns>True when some segment is within reach.</returns>
        public bool WithinReach(Vector2d p, double radius, out int surfaceId)
        {
            foreach (Solid box in m_Solids)
            {
                if (p.X >= box.MinX && p.X <= box.MaxX && p.Y >= box.MinY && p.Y <= box.MaxY)
                {
                    surfaceId = box.Id;
                    return true;
                }
            }
            double best = radius;
            surfaceId = 0;
            for (int k = First(p.X - radius); k < m_Segments.Length && m_Segments[k].MinX <= p.X + radius; k++)
            {
                Segment seg = m_Segments[k];
                double ex = seg.Bx - seg.Ax, ey = seg.By - seg.Ay;
                double u = Math.Clamp(((p.X - seg.Ax) * ex + (p.Y - seg.Ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
                double qx = p.X - (seg.Ax + u * ex), qy = p.Y - (seg.Ay + u * ey);
                double distance = Math.Sqrt(qx * qx + qy * qy);
                if (distance <= best)
                {
                    best = distance;
                    surfaceId = seg.Id;
                }
            }
            return surfaceId != 0;
        }

        /// <summary>
        /// Box2D's time-of-impact solver (<c>b2TimeOfImpact</c>) for a point swept a → b past each segment, in double: at the
        /// current time t₁ the distance g and unit direction n from the segment's closest point; the separation along that
        /// fixed axis, g + (t − t₁)·(d·n), is rooted for the target by bisection and secant steps in turn (the first t within
        /// the tolerance is taken), the distance measured there again, and so on, at most 20 times. The earliest stop strictly
        /// inside the step, where the distance is below target + tolerance, is returned.
        /// </summary>
        /// <param name="a">Start of the step.</param>
        /// <param name="b">End of the step.</param>
        /// <param name="target">Target separation T (world units).</param>
        /// <param name="tolerance">Tolerance around T (world units).</param>
        /// <param name="fraction">Fraction of the step at the stop.</param>
        /// <param name="surfaceId">Surface id stopped on.</param>
        /// <returns>True when the solver stops inside the step on some segment.</returns>
        public bool SolverStop(Vector2d a, Vector2d b, double target, double tolerance, out double fraction, out int surfaceId) =>
            SolverStop(a, b, target, tolerance, out fraction, out surfaceId, out _);

        /// <summary><see cref="SolverStop(Vector2d, Vector2d, double, double, out double, out int)"/> that also names the segment (an index, −1 for none).</summary>
        /// <param name="a">Start of the step.</param>
        /// <param name="b">End of the step.</param>
        /// <param name="target">Target separation T (world units).</param>
        /// <param name="tolerance">Tolerance around T (world units).</param>
        /// <param name="fraction">Fraction of the step at the stop.</param>
        /// <param name="surfaceId">Surface id stopped on.</param>
        /// <param name="segment">Index of the segment stopped on.</param>
        /// <returns>True when the solver stops inside the step on some segment.</returns>
        public bool SolverStop(Vector2d a, Vector2d b, double target, double tolerance, out double fraction, out int surfaceId, out int segment)
        {
            double reach = target + tolerance;
            double lo = Math.Min(a.X, b.X) - reach, hi = Math.Max(a.X, b.X) + reach;
            fraction = double.PositiveInfinity;
            surfaceId = 0;
            segment = -1;
            for (int k = First(lo); k < m_Segments.Length && m_Segments[k].MinX <= hi; k++)
            {
                double t = SegmentStop(a, b, m_Segments[k], target, tolerance);
                if (t < fraction)
                {
                    fraction = t;
                    surfaceId = m_Segments[k].Id;
                    segment = k;
                }
            }
            return surfaceId != 0;
        }

        static double SegmentStop(Vector2d a, Vector2d b, in Segment seg, double target, double tolerance)
        {
            double dx = b.X - a.X, dy = b.Y - a.Y;
            double ex = seg.Bx - seg.Ax, ey = seg.By - seg.Ay;
            double t1 = 0.0;
            for (int iteration = 0; iteration < 20; iteration++)
            {
                double px = a.X + t1 * dx, py = a.Y + t1 * dy;
                double u = Math.Clamp(((px - seg.Ax) * ex + (py - seg.Ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
                double qx = px - (seg.Ax + u * ex), qy = py - (seg.Ay + u * ey);
                double gap = Math.Sqrt(qx * qx + qy * qy);
                if (gap < target + tolerance)
                    return gap > 0.0 && t1 > 0.0 && t1 < 1.0 ? t1 : double.PositiveInfinity;
                double rate = (dx * qx + dy * qy) / gap; // d·n: the separation along the fixed axis n changes linearly
                double sEnd = gap + (1.0 - t1) * rate;
                if (sEnd > target - tolerance)
                    return double.PositiveInfinity; // separated, or within the tolerance only at the end of the step
                double lo = t1, hi = 1.0, sLo = gap, sHi = sEnd, t = double.NaN;
                for (int i = 0; i < 50; i++)
                {
                    double m = (i & 1) != 0 ? lo + (target - sLo) * (hi - lo) / (sHi - sLo) : 0.5 * (lo + hi);
                    double s = gap + (m - t1) * rate;
                    if (Math.Abs(s - target) < tolerance)
                    {
                        t = m;
                        break;
                    }
                    if (s > target)
                    {
                        lo = m;
                        sLo = s;
                    }
                    else
                    {
                        hi = m;
                        sHi = s;
                    }
                }
                if (!(t > t1))
                    return double.PositiveInfinity;
                t1 = t;
            }
            return double.PositiveInfinity;
        }

        static double CapsuleEntry(double px, double py, double dx, double dy, in Segment seg, double r)
        {
            double best = double.PositiveInfinity;
            double ex = seg.Bx - seg.Ax, ey = seg.By - seg.Ay;
            double length = Math.Sqrt(ex * ex + ey * ey);
            double nx = -ey / length, ny = ex / length;
            double side = nx * (px - seg.Ax) + ny * (py - seg.Ay); // signed distance of the start from the line
            double approach = nx * dx + ny * dy;
            double sign = side >= 0.0 ? 1.0 : -1.0;
            if (approach * sign < 0.0)
            {
                double t = (sign * r - side) / approach; // n·(p + t·d − a) = ±r
                double u = ((px + t * dx - seg.Ax) * ex + (py + t * dy - seg.Ay) * ey) / (length * length);
                if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0)
                    best = t;
            }
            if (r > 0.0)
            {
                best = Math.Min(best, CircleEntry(px - seg.Ax, py - seg.Ay, dx, dy, r));
                best = Math.Min(best, CircleEntry(px - seg.Bx, py - seg.By, dx, dy, r));
            }
            return best;
        }

        /// <summary>|w + t·d|² = r² with w the start relative to the centre: the smaller root, when it lies in [0, 1].</summary>
        static double CircleEntry(double wx, double wy, double dx, double dy, double r)
        {
            Quadratic.Roots(dx * dx + dy * dy, 2.0 * (wx * dx + wy * dy), wx * wx + wy * wy - r * r, out double t, out _);
            return t >= 0.0 && t <= 1.0 ? t : double.PositiveInfinity;
        }

        int First(double minX)
        {
            double key = minX - m_MaxWidth;
            int lo = 0, hi = m_Segments.Length;
            while (lo < hi)
            {
                int mid = (lo + hi) >> 1;
                if (m_Segments[mid].MinX < key)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            return lo;
        }
    }
}
