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
            float widen = 1e-6f + 2e-6f * (Math.Abs(a.X) + Math.Abs(a.Y) + Math.Abs(b.X) + Math.Abs(b.Y) + Math.Abs(d.X) + Math.Abs(d.Y) + radius);
            radius += widen;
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
            float end2 = EndCircle(radius, widen);
            CircleEntry(a, end2, d, dd, ref t);
            if (ee > 0f)
            {
                CircleEntry(b, end2, d, dd, ref t);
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
            float widen = 1e-6f + 2e-6f * (L1(p0) + L1(p1) + L1(p2) + L1(p3) + L1(d) + radius);
            radius += widen;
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
            float corner2 = EndCircle(radius, widen);
            CircleEntry(p0, corner2, d, dd, ref t);
            CircleEntry(p1, corner2, d, dd, ref t);
            CircleEntry(p2, corner2, d, dd, ref t);
            CircleEntry(p3, corner2, d, dd, ref t);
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

        /// <summary>
        /// <see cref="SegmentEntry"/> for a 2-point core, mostly without roots. The obstacle, the parallelogram P = ab ⊕ −core
        /// (corners p0 = a − c0, p1 = p0 + e, p3 = p0 + g, p2 = p1 + g with e = b − a, g = c0 − c1) grown by the radius, lies
        /// inside S, P's two slabs each grown by the radius; S and the obstacle differ only in P's four corner regions (where
        /// a point lies beyond the ends of both edges meeting at the corner), S with square corners, the obstacle with the
        /// corners' circles. The ray t·d enters S first (one division per slab). If that point lies outside every corner region,
        /// on a grown edge within the extent of that edge or of its neighbour, it is in the obstacle too: the same time. If it
        /// lies in a corner region, the obstacle is entered, if at all, through that corner's circle before the ray leaves the
        /// region (the region's sides cross S only within the circle, and a ray leaves the convex S once), so the circle's
        /// entry is the answer and a missed circle means no contact. The circle is grown by the widening once more
        /// (<see cref="EndCircle"/>): a ray nearly along an edge leaves the region next to the point where its side, the
        /// grown edge and the circle meet, and there float rounding alone would decide whether it grazes the circle. Only a
        /// point clearly inside a corner region counts as one; within rounding of its sides the slab entry stands, never later
        /// than the obstacle's (S holds it). Starts inside S and nearly parallel e and g (where S reaches far past the
        /// obstacle) take <see cref="SegmentEntry"/>.
        /// <paramref name="across"/> and <paramref name="acrossCore"/> are unit normals of e and g (any direction would keep
        /// S a superset; these make it tight); each slab is taken over all four corners, so their rounding cannot shrink S.
        /// </summary>
        internal static bool ParallelogramEntry(Vector2 a, Vector2 b, Vector2 across, float radius, Span<Vector2> core, Vector2 acrossCore, Vector2 d,
            float maxT, out float t)
        {
            Vector2 c0 = core[0], c1 = core[1];
            Vector2 p0 = a - c0, p1 = b - c0, p2 = b - c1, p3 = a - c1;
            Vector2 e = b - a, g = c0 - c1;
            float sine = across.X * acrossCore.Y - across.Y * acrossCore.X;
            if (!(Vector2.Dot(e, e) > 0f) || !(Vector2.Dot(g, g) > 0f) || !(Math.Abs(sine) > 0.1f))
                return SegmentEntry(a, b, radius, core, 2, d, maxT, out t);

            float widen = 1e-6f + 2e-6f * (L1(p0) + L1(p1) + L1(p2) + L1(p3) + L1(d) + radius);
            float w = radius + widen;
            float t0 = 0f, t1 = maxT;
            t = 0f;
            // The grown edge the ray enters S through (from edgeStart along edgeDirection) and the direction of the edges
            // meeting it, pointing from it into P.
            Vector2 edgeStart = default, edgeDirection = default, inward = default;
            if (!EnterSlab(p0, p3, e, g, across, w, d, ref t0, ref t1, ref edgeStart, ref edgeDirection, ref inward) ||
                !EnterSlab(p0, p1, g, e, acrossCore, w, d, ref t0, ref t1, ref edgeStart, ref edgeDirection, ref inward))
            {
                return false;
            }
            if (!(t0 > 0f))
                return SegmentEntry(a, b, radius, core, 2, d, maxT, out t);

            Vector2 entry = t0 * d;
            float along = Vector2.Dot(entry - edgeStart, edgeDirection), length = Vector2.Dot(edgeDirection, edgeDirection);
            Vector2 corner;
            if (along < -1e-3f * length)
                corner = edgeStart;
            else if (along > (1f + 1e-3f) * length)
                corner = edgeStart + edgeDirection;
            else
            {
                t = t0;
                return true; // on a grown edge, within its extent
            }
            if (!(Vector2.Dot(entry - corner, inward) < -1e-3f * Vector2.Dot(inward, inward)))
            {
                t = t0;
                return true; // beside the neighbouring edge (or within rounding of it): in the obstacle too
            }

            float circle = float.PositiveInfinity;
            CircleEntry(corner, EndCircle(w, widen), d, Vector2.Dot(d, d), ref circle);
            if (!(circle <= maxT))
                return false; // the corner circle is missed, or met too late
            t = Math.Max(circle, t0);
            return true;
        }

        // One slab of P: its edges q0 → q0 + along and q2 → q2 + along with q2 = q0 + other, u (about) their unit normal.
        // Narrows [t0, t1] to where t·d lies within the slab grown by w, and when the ray enters it later than every slab so
        // far, keeps the grown edge it enters through and the direction from that edge into P.
        static bool EnterSlab(Vector2 q0, Vector2 q2, Vector2 along, Vector2 other, Vector2 u, float w, Vector2 d, ref float t0, ref float t1,
            ref Vector2 edgeStart, ref Vector2 edgeDirection, ref Vector2 inward)
        {
            Vector2 q1 = q0 + along, q3 = q2 + along;
            float s0 = Vector2.Dot(q0, u), s1 = Vector2.Dot(q1, u), s2 = Vector2.Dot(q2, u), s3 = Vector2.Dot(q3, u);
            float lo = Math.Min(Math.Min(s0, s1), Math.Min(s2, s3)) - w;
            float hi = Math.Max(Math.Max(s0, s1), Math.Max(s2, s3)) + w;
            float du = Vector2.Dot(d, u);
            if (du == 0f)
                return lo <= 0f && hi >= 0f;

            float enter = (du > 0f ? lo : hi) / du, leave = (du > 0f ? hi : lo) / du;
            if (enter > t0)
            {
                t0 = enter;
                // From the low side the ray meets the edge lower along u, from the high side the other.
                bool firstEdge = du > 0f ? s0 + s1 <= s2 + s3 : s0 + s1 >= s2 + s3;
                edgeStart = firstEdge ? q0 : q2;
                edgeDirection = along;
                inward = firstEdge ? other : -other;
            }
            t1 = Math.Min(t1, leave);
            return t0 <= t1;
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

        // |t·d − v|² = r²: a·t² − 2·h·t + c = 0 with h = d·v, c = |v|² − r², discriminant a·r² − (d × v)²; the entry
        // root written c / (h + √disc) stays accurate when the ray grazes. c ≤ 0 (the start within an end circle grown
        // beyond the sides, see EndCircle) gives 0.
        static void CircleEntry(Vector2 v, float r2, Vector2 d, float dd, ref float t)
        {
            float h = Vector2.Dot(d, v);
            float cross = d.X * v.Y - d.Y * v.X;
            float disc = dd * r2 - cross * cross;
            if (h > 0f && disc >= 0f)
                t = Math.Min(t, Math.Max(0f, (Vector2.Dot(v, v) - r2) / (h + (float)Math.Sqrt(disc))));
        }

        // The squared radius of an end (corner) circle: the sides' widened radius grown by the widening once more. A ray
        // nearly along a side that crosses the side's line at its end meets the circle there at a tangent, so in float the
        // side's extent test and the circle's discriminant could both reject it, and the whole entry would be lost (or a
        // later piece reported). Every such ray passes the end within rounding of the widened radius, far inside this one;
        // the circle's entry stays no later than the obstacle's, which lies inside it.
        static float EndCircle(float radius, float widen) => (radius + widen) * (radius + widen);
    }
}
