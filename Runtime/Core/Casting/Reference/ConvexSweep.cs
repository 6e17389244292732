using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Narrow phase of the reference casters: sweeps one rounded convex probe against one rounded convex target, in closed form.
    /// <para>
    /// A convex proxy is a core polygon (1 point, a 2-point segment, or a counter-clockwise convex polygon) grown by a radius.
    /// The probe (centre c, core B, radius rB) touches the target (core A, radius rA) exactly when
    /// dist(c, A ⊕ (−B)) ≤ rA + rB. The probe cores are centrally symmetric (−B = B), so the configuration-space obstacle is
    /// M = A ⊕ B grown by R = rA + rB, and the sweep becomes a ray c(t) = t·d (coordinates relative to the sweep start)
    /// against that rounded polygon. Its boundary is M's edges pushed out by R plus a circle of radius R at every vertex,
    /// so the first entry is the earliest hit among those offset edges and circles (<see cref="RoundedPolygonRay"/>): exact,
    /// no iteration (what a GJK conservative-advancement cast converges to, reached directly because the cores are tiny polygons).
    /// </para>
    /// </summary>
    internal static class ConvexSweep
    {
        internal const int k_MaxTargetVertices = 8;
        internal const int k_MaxProbeVertices = 4;
        internal const int k_MaxDifferenceVertices = k_MaxTargetVertices + k_MaxProbeVertices;

        /// <summary>
        /// Sweeps <paramref name="probe"/> along the input's translation against <paramref name="target"/> (all coordinates
        /// relative to the sweep start) and applies the exact-mode rules unless the input is conservative. Returns false when
        /// this target gives no qualifying contact at or before the input's maximum fraction.
        /// </summary>
        internal static bool Sweep(in RoundedConvex target, in RoundedConvex probe, in ConvexSweepInput input, Span<Vector2> scratch,
            out ConvexSweepOutput output)
        {
            output = default;
            int count = MinkowskiSum(target.Points, target.Count, probe.Points, probe.Count, scratch);
            float radius = target.Radius + probe.Radius;
            bool proper = ConvexDistance.IsProper(scratch, count);
            Vector2 translation = input.Translation;
            bool exact = !input.Conservative;
            Vector2 normal = default;
            float fraction;
            if (input.MayTouchAtStart && ConvexDistance.FromOrigin(scratch, count, proper, translation, out normal) <= radius)
            {
                // Started touching: kept when the motion goes into the surface (or there is no motion), from its front side.
                // Within float noise a tangential slide counts as leaving and a sub-noise sweep as no motion.
                float noise = 1e-6f * (1f + translation.Length());
                bool into = Vector2.Dot(normal, translation) < -noise || Vector2.Dot(translation, translation) <= noise * noise;
                if (exact && (!into || (input.OneSided && !(Vector2.Dot(normal, input.Front) > 0f))))
                    return false;
                fraction = 0f;
                output.StartedInside = true;
            }
            else if (!RoundedPolygonRay.Cast(scratch, count, proper, radius, translation, input.MaxFraction, exact, out fraction, out normal) ||
                     (exact && input.OneSided && !(Vector2.Dot(normal, input.Front) > 0f)))
            {
                return false;
            }

            output.Fraction = fraction;
            output.Normal = normal;
            output.Point = ContactFeatures.Point(target.Points, target.Count, target.Radius, probe.Points, probe.Count, fraction * translation, normal);
            return true;
        }

        /// <summary>
        /// Writes M = A ⊕ B into <paramref name="result"/> and returns its vertex count (≤ 12). Both inputs are convex and
        /// counter-clockwise (a 2-point segment is a 2-gon with two opposite edges); every edge of M is an edge of A or of B,
        /// so merging the two edge lists by angle, each started at its lowest vertex, walks M's boundary in O(n + m).
        /// </summary>
        internal static int MinkowskiSum(ReadOnlySpan<Vector2> a, int n, ReadOnlySpan<Vector2> b, int m, Span<Vector2> result)
        {
            if (m == 1 || n == 1)
            {
                Vector2 offset = m == 1 ? b[0] : a[0];
                ReadOnlySpan<Vector2> many = m == 1 ? a : b;
                int manyCount = m == 1 ? n : m;
                for (int i = 0; i < manyCount; i++)
                    result[i] = many[i] + offset;

                return manyCount;
            }

            int la = Lowest(a, n);
            int lb = Lowest(b, m);
            int total = n + m;
            int ia = 0, ib = 0;
            float keyA = PseudoAngle(a[(la + 1) % n] - a[la]);
            float keyB = PseudoAngle(b[(lb + 1) % m] - b[lb]);
            for (int k = 0; k < total; k++)
            {
                result[k] = a[(la + ia) % n] + b[(lb + ib) % m];
                if (ib >= m || (ia < n && keyA <= keyB))
                {
                    ia++;
                    keyA = ia < n ? PseudoAngle(a[(la + ia + 1) % n] - a[(la + ia) % n]) : 0f;
                }
                else
                {
                    ib++;
                    keyB = ib < m ? PseudoAngle(b[(lb + ib + 1) % m] - b[(lb + ib) % m]) : 0f;
                }
            }

            return total;
        }

        /// <summary>Index of the lowest vertex (smallest y, then smallest x).</summary>
        internal static int Lowest(ReadOnlySpan<Vector2> v, int count)
        {
            int best = 0;
            for (int i = 1; i < count; i++)
            {
                if (v[i].Y < v[best].Y || (v[i].Y == v[best].Y && v[i].X < v[best].X))
                    best = i;
            }

            return best;
        }

        /// <summary>
        /// A monotone stand-in for the direction's angle in [0, 2π): the "diamond angle" in [0, 4), one division, no trigonometry.
        /// Undefined (NaN) for a zero vector; callers never pass one (targets and probes have no zero-length edges).
        /// </summary>
        internal static float PseudoAngle(Vector2 e)
        {
            if (e.Y >= 0f)
                return e.X >= 0f ? e.Y / (e.X + e.Y) : 1f - e.X / (e.Y - e.X);

            return e.X < 0f ? 2f - e.Y / (-e.X - e.Y) : 3f + e.X / (e.X - e.Y);
        }
    }
}
