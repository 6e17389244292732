using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Distance from the origin to a convex polygon (1 point, a segment, or a counter-clockwise polygon that may have zero area)
    /// and the separating direction, for the started-inside test of <see cref="ConvexSweep"/>.
    /// </summary>
    internal static class ConvexDistance
    {
        // A polygon whose doubled area is below this fraction of its longest edge squared is treated as the segment it nearly is.
        const float k_ThinRatio = 1e-6f;

        /// <summary>
        /// Returns the distance from the origin to polygon <paramref name="m"/> (0 when inside or on it) and, in
        /// <paramref name="normal"/>, the unit direction from the polygon toward the origin: from the closest point when
        /// outside, the face of least penetration when inside. Where that is ambiguous (the origin on a segment, on a point)
        /// it picks the side facing against <paramref name="motion"/>, so touching a surface while moving into it reads as "into".
        /// </summary>
        internal static float FromOrigin(ReadOnlySpan<Vector2> m, int count, bool proper, Vector2 motion, out Vector2 normal)
        {
            if (count == 1)
            {
                Vector2 away = -m[0];
                float len = away.Length();
                normal = len > Tiny(m[0]) ? away / len : Opposing(motion);
                return len;
            }

            return proper ? FromPolygon(m, count, out normal) : FromSegment(m, count, motion, out normal);
        }

        /// <summary>
        /// True when the polygon has real area: at least 3 vertices and a doubled area above a small fraction of its longest edge
        /// squared. Otherwise it is treated as the segment (or point) it nearly is.
        /// </summary>
        internal static bool IsProper(ReadOnlySpan<Vector2> m, int count)
        {
            if (count < 3)
                return false;

            float area2 = 0f;
            float longest2 = 0f;
            for (int i = 0; i < count; i++)
            {
                Vector2 v = m[i] - m[0];
                Vector2 w = m[i + 1 == count ? 0 : i + 1] - m[0];
                area2 += v.X * w.Y - v.Y * w.X;
                longest2 = Math.Max(longest2, Vector2.DistanceSquared(v, w));
            }

            return area2 > k_ThinRatio * longest2;
        }

        static float FromPolygon(ReadOnlySpan<Vector2> m, int count, out Vector2 normal)
        {
            // Inside when the origin is behind every edge (signed distance s = −v·n < 0); then the least negative s is the exit.
            bool inside = true;
            float bestS = float.NegativeInfinity;
            float bestD2 = float.PositiveInfinity;
            Vector2 insideNormal = default;
            normal = default;
            for (int i = 0; i < count; i++)
            {
                Vector2 v = m[i];
                Vector2 e = m[i + 1 == count ? 0 : i + 1] - v;
                float len2 = Vector2.Dot(e, e);
                if (!(len2 > 0f))
                    continue;

                var n = new Vector2(e.Y, -e.X) / (float)Math.Sqrt(len2);
                float s = -Vector2.Dot(v, n);
                if (s >= 0f)
                    inside = false;

                if (s > bestS)
                {
                    bestS = s;
                    insideNormal = n;
                }

                float u = Math.Clamp(-Vector2.Dot(v, e) / len2, 0f, 1f);
                Vector2 q = v + u * e;
                float d2 = Vector2.Dot(q, q);
                if (d2 < bestD2)
                {
                    bestD2 = d2;
                    float len = (float)Math.Sqrt(d2);
                    normal = (u > 0f && u < 1f) || !(len > Tiny(q)) ? n : -q / len;
                }
            }

            if (inside)
            {
                normal = insideNormal;
                return 0f;
            }

            return (float)Math.Sqrt(bestD2);
        }

        static float FromSegment(ReadOnlySpan<Vector2> m, int count, Vector2 motion, out Vector2 normal)
        {
            // A zero-area polygon is the segment between its two farthest vertices.
            Vector2 p = m[0];
            Vector2 q = Farthest(m, count, p);
            p = Farthest(m, count, q);
            Vector2 e = q - p;
            float len2 = Vector2.Dot(e, e);
            if (!(len2 > 0f))
            {
                float len0 = p.Length();
                normal = len0 > Tiny(p) ? -p / len0 : Opposing(motion);
                return len0;
            }

            var side = new Vector2(e.Y, -e.X) / (float)Math.Sqrt(len2);
            float s = -Vector2.Dot(p, side);
            float u = Math.Clamp(-Vector2.Dot(p, e) / len2, 0f, 1f);
            Vector2 closest = p + u * e;
            float len = closest.Length();
            float tiny = Tiny(closest) + Tiny(e);
            if (u > 0f && u < 1f)
                normal = Math.Abs(s) > tiny ? (s > 0f ? side : -side) : AgainstMotion(motion, side);
            else
                normal = len > tiny ? -closest / len : AgainstMotion(motion, side);

            return len;
        }

        static Vector2 Farthest(ReadOnlySpan<Vector2> m, int count, Vector2 from)
        {
            Vector2 best = m[0];
            float bestD2 = -1f;
            for (int i = 0; i < count; i++)
            {
                float d2 = Vector2.DistanceSquared(m[i], from);
                if (d2 > bestD2)
                {
                    bestD2 = d2;
                    best = m[i];
                }
            }

            return best;
        }

        // ±axis, whichever faces against the motion (axis itself when there is no motion).
        static Vector2 AgainstMotion(Vector2 motion, Vector2 axis) => Vector2.Dot(axis, motion) <= 0f ? axis : -axis;

        // Any direction will do when the centres coincide: against the motion, or up when there is none.
        static Vector2 Opposing(Vector2 motion)
        {
            float len = motion.Length();
            return len > 0f ? -motion / len : new Vector2(0f, 1f);
        }

        // Below this length a direction is float noise at the scale of v (world units).
        static float Tiny(Vector2 v) => 1e-6f * (1f + Math.Abs(v.X) + Math.Abs(v.Y));
    }
}
