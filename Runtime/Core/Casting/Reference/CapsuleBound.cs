using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Closed-form bounds for <see cref="ReferenceQuery"/>: when a point swept along d first comes within a radius of a segment
    /// (a capsule in configuration space), in float with the radius widened by float noise, so the answer is never later than
    /// the exact one. Used to cull primitives much smaller than the probe by their bounding disc, to stand for, order and
    /// prune thin subtrees by their bounding capsule (<see cref="SegmentEntry"/>, for a point or a capsule core), to skip
    /// small segments a capsule core cannot reach by the best hit, and to give conservative sweeps of round probes their
    /// fraction without the general narrow phase.
    /// </summary>
    internal static class CapsuleBound
    {
        /// <summary>
        /// The first fraction t in [0, <paramref name="maxT"/>] at which the point t·d comes within <paramref name="radius"/> of
        /// the segment ab (a = b: a point), 0 when it starts within; coordinates relative to the sweep start. The entry is on one
        /// of the two sides, offset by the radius from the line ab, or on the circle of that radius around a or b, whichever the
        /// ray meets first. Float throughout, with the radius widened by float noise of the coordinates, so rounding never
        /// makes the capsule look later or smaller than it is: a bound for the culling and conservative sweeps only.
        /// </summary>
        internal static bool Entry(Vector2 a, Vector2 b, float radius, Vector2 d, float maxT, out float t)
        {
            radius += 1e-6f + 2e-6f * (Math.Abs(a.X) + Math.Abs(a.Y) + Math.Abs(b.X) + Math.Abs(b.Y) + Math.Abs(d.X) + Math.Abs(d.Y) + radius);
            Vector2 e = b - a;
            float ee = Vector2.Dot(e, e);
            float u = ee > 0f ? Math.Clamp(-Vector2.Dot(a, e) / ee, 0f, 1f) : 0f;
            float r2 = radius * radius;
            if ((a + u * e).LengthSquared() <= r2)
            {
                t = 0f;
                return true; // already within reach at the start
            }

            t = float.PositiveInfinity;
            float dd = Vector2.Dot(d, d);
            CircleEntry(a, r2, d, dd, ref t);
            if (ee > 0f)
            {
                CircleEntry(b, r2, d, dd, ref t);
                SideEntry(a, e, ee, new Vector2(-e.Y, e.X) / (float)Math.Sqrt(ee), radius, d, ref t); // the side facing the origin
            }

            return t <= maxT;
        }

        /// <summary>
        /// A bounding-disc (centre c relative to the sweep start) entry for a probe of a 1- or 2-point core: the point t·d
        /// against the capsule c ⊕ core grown by disc radius + probe radius (the core is symmetric, so c ⊕ −core = c ⊕ core).
        /// </summary>
        internal static bool DiscEntry(Vector2 c, float radius, Span<Vector2> core, int coreCount, Vector2 d, float maxT, out float t) =>
            Entry(c + core[0], coreCount == 1 ? c + core[0] : c + core[1], radius, d, maxT, out t);

        /// <summary>
        /// The first fraction in [0, <paramref name="maxT"/>] at which a probe core (1 point, or the 2-point segment
        /// core0–core1 of a capsule, relative to the probe's centre) swept along d comes within <paramref name="radius"/> of the
        /// segment ab (relative to the sweep start; a = b: a point). Two segments that do not cross are closest at an end of one
        /// of them, so before they first come within the radius every end-to-segment distance exceeds it and at that moment one
        /// equals it: the entry is the earliest of four capsule entries (each end of the core against ab, each end of ab
        /// against the core, the latter moving by −d relative to the end), or 0 when the segments cross at the start. Widened
        /// by float noise like <see cref="Entry"/>: a bound, never later than the exact entry.
        /// </summary>
        internal static bool SegmentEntry(Vector2 a, Vector2 b, float radius, Span<Vector2> core, int coreCount, Vector2 d, float maxT, out float t)
        {
            Vector2 c0 = core[0];
            if (coreCount == 1)
                return Entry(a - c0, b - c0, radius, d, maxT, out t);
            Vector2 c1 = core[1];
            if (Cross(a, b, c0, c1))
            {
                t = 0f;
                return true;
            }

            // The four capsule entries at once: the obstacle ab ⊕ −core is the parallelogram p0 p1 p2 p3 grown by the radius,
            // whose boundary is its four corner circles and its four edges pushed out (two edges along e = b − a, two along
            // g = c0 − c1). Each corner and each edge is shared by two of the capsules, so each is swept once; the radius is
            // widened by at least what each capsule's own Entry would add.
            Vector2 p0 = a - c0, p1 = b - c0, p2 = b - c1, p3 = a - c1;
            radius += 1e-6f + 2e-6f * (L1(p0) + L1(p1) + L1(p2) + L1(p3) + L1(d) + radius);
            float r2 = radius * radius;
            Vector2 e = b - a, g = c0 - c1;
            float ee = Vector2.Dot(e, e), gg = Vector2.Dot(g, g);
            if (Within(p0, e, ee, r2) || Within(p3, e, ee, r2) || Within(p0, g, gg, r2) || Within(p1, g, gg, r2))
            {
                t = 0f;
                return true; // already within reach at the start
            }

            t = float.PositiveInfinity;
            float dd = Vector2.Dot(d, d);
            CircleEntry(p0, r2, d, dd, ref t);
            CircleEntry(p1, r2, d, dd, ref t);
            CircleEntry(p2, r2, d, dd, ref t);
            CircleEntry(p3, r2, d, dd, ref t);
            if (ee > 0f)
            {
                var n = new Vector2(-e.Y, e.X) / (float)Math.Sqrt(ee);
                SideEntry(p0, e, ee, n, radius, d, ref t);
                SideEntry(p3, e, ee, n, radius, d, ref t);
            }
            if (gg > 0f)
            {
                var n = new Vector2(-g.Y, g.X) / (float)Math.Sqrt(gg);
                SideEntry(p0, g, gg, n, radius, d, ref t);
                SideEntry(p1, g, gg, n, radius, d, ref t);
            }
            return t <= maxT;
        }

        static float L1(Vector2 v) => Math.Abs(v.X) + Math.Abs(v.Y);

        /// <summary>Whether the origin lies within √<paramref name="r2"/> of the segment from q along <paramref name="e"/>.</summary>
        static bool Within(Vector2 q, Vector2 e, float ee, float r2)
        {
            float u = ee > 0f ? Math.Clamp(-Vector2.Dot(q, e) / ee, 0f, 1f) : 0f;
            return (q + u * e).LengthSquared() <= r2;
        }

        /// <summary>
        /// The origin, w = −q·n from the line through q along e (n its unit normal), enters the side facing it at
        /// (t·d − q)·n = sign(w)·radius, if that point projects onto the segment q → q + e.
        /// </summary>
        static void SideEntry(Vector2 q, Vector2 e, float ee, Vector2 n, float radius, Vector2 d, ref float t)
        {
            float w = -Vector2.Dot(q, n), dn = Vector2.Dot(d, n);
            if (Math.Abs(w) > radius && dn != 0f)
            {
                float ts = ((w > 0f ? radius : -radius) - w) / dn;
                float along = Vector2.Dot(ts * d - q, e);
                if (ts >= 0f && along >= 0f && along <= ee)
                    t = Math.Min(t, ts);
            }
        }

        /// <summary>
        /// Contact features of a closed-form bound entered at fraction <paramref name="t"/>: the point of the segment ab nearest
        /// the probe core there, and the unit normal from it towards the core (+Y when they touch), so a conservative hit
        /// names the surface it approaches. For a 1-point core this is the projection of the core point onto ab.
        /// </summary>
        internal static void Features(Vector2 a, Vector2 b, Span<Vector2> core, int coreCount, float t, Vector2 d, out Vector2 point, out Vector2 normal)
        {
            Vector2 p = t * d + core[0];
            Vector2 q = coreCount == 1 ? p : t * d + core[1];
            // The projection of p onto ab first (the only candidate for a 1-point core), then the other three end pairs.
            point = Nearest(a, b, p);
            Vector2 onCore = p;
            float best = (p - point).LengthSquared();
            if (coreCount > 1)
            {
                Consider(Nearest(a, b, q), q, ref best, ref point, ref onCore);
                Consider(a, Nearest(p, q, a), ref best, ref point, ref onCore);
                Consider(b, Nearest(p, q, b), ref best, ref point, ref onCore);
            }
            Vector2 away = onCore - point;
            float length = away.Length();
            normal = length > 0f ? away / length : new Vector2(0f, 1f);
        }

        static void Consider(Vector2 onTarget, Vector2 onCore, ref float best, ref Vector2 point, ref Vector2 core)
        {
            float squared = (onCore - onTarget).LengthSquared();
            if (squared < best)
            {
                best = squared;
                point = onTarget;
                core = onCore;
            }
        }

        /// <summary>The point of segment ab nearest <paramref name="p"/>.</summary>
        static Vector2 Nearest(Vector2 a, Vector2 b, Vector2 p)
        {
            Vector2 e = b - a;
            float ee = Vector2.Dot(e, e);
            return ee > 0f ? a + Math.Clamp(Vector2.Dot(p - a, e) / ee, 0f, 1f) * e : a;
        }

        /// <summary>Whether segments ab and cd meet (touching or collinear overlap counts, which only makes a bound earlier).</summary>
        static bool Cross(Vector2 a, Vector2 b, Vector2 c, Vector2 d)
        {
            float o1 = Orientation(a, b, c), o2 = Orientation(a, b, d), o3 = Orientation(c, d, a), o4 = Orientation(c, d, b);
            return o1 * o2 <= 0f && o3 * o4 <= 0f;
        }

        static float Orientation(Vector2 a, Vector2 b, Vector2 c) => (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);

        // |t·d − v|² = r²: a·t² − 2·h·t + c = 0 with h = d·v, c = |v|² − r² > 0 (outside), discriminant a·r² − (d × v)²; the entry
        // root written c / (h + √disc) stays accurate when the ray grazes.
        static void CircleEntry(Vector2 v, float r2, Vector2 d, float dd, ref float t)
        {
            float h = Vector2.Dot(d, v);
            float cross = d.X * v.Y - d.Y * v.X;
            float disc = dd * r2 - cross * cross;
            if (h > 0f && disc >= 0f)
                t = Math.Min(t, (Vector2.Dot(v, v) - r2) / (h + (float)Math.Sqrt(disc)));
        }
    }
}
