using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Closed-form bounds for <see cref="ReferenceQuery"/>: when a point swept along d first comes within a radius of a segment
    /// (a capsule in configuration space), in float with the radius widened by float noise, so the answer is never later than
    /// the exact one. Used to cull primitives much smaller than the probe by their bounding disc and to give conservative
    /// sweeps of round probes their fraction without the general narrow phase.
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
                // Sides: the origin lies w = −a·n from the line (n the unit normal); it enters the side facing it at
                // (t·d − a)·n = sign(w)·radius, if that point projects onto the segment.
                var n = new Vector2(-e.Y, e.X) / (float)Math.Sqrt(ee);
                float w = -Vector2.Dot(a, n), dn = Vector2.Dot(d, n);
                if (Math.Abs(w) > radius && dn != 0f)
                {
                    float ts = ((w > 0f ? radius : -radius) - w) / dn;
                    float along = Vector2.Dot(ts * d - a, e);
                    if (ts >= 0f && along >= 0f && along <= ee)
                        t = Math.Min(t, ts);
                }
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
        /// Contact features of a bounding disc centred at <paramref name="c"/> entered at fraction <paramref name="t"/> by a probe
        /// with a two-point core (<paramref name="core0"/>, <paramref name="core1"/>, relative to its centre): the point is the
        /// disc's centre, the normal points from it to the nearest point of the core there, so it faces the probe as the
        /// surface under the disc does.
        /// </summary>
        internal static void DiscFeatures(Vector2 c, Vector2 core0, Vector2 core1, float t, Vector2 d, out Vector2 point, out Vector2 normal)
        {
            Vector2 from = t * d + core0, e = core1 - core0;
            float ee = Vector2.Dot(e, e);
            Vector2 nearest = ee > 0f ? from + Math.Clamp(Vector2.Dot(c - from, e) / ee, 0f, 1f) * e : from;
            Vector2 away = nearest - c;
            float length = away.Length();
            point = c;
            normal = length > 0f ? away / length : new Vector2(0f, 1f);
        }

        /// <summary>The conservative hit of an entry at t: the nearest point of segment ab to the probe centre t·d.</summary>
        internal static void Features(Vector2 a, Vector2 b, float t, Vector2 d, out Vector2 point, out Vector2 normal)
        {
            Vector2 centre = t * d, e = b - a;
            float ee = Vector2.Dot(e, e);
            point = ee > 0f ? a + Math.Clamp(Vector2.Dot(centre - a, e) / ee, 0f, 1f) * e : a;
            Vector2 away = centre - point;
            float length = away.Length();
            normal = length > 0f ? away / length : new Vector2(0f, 1f);
        }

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
