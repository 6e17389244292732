using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>Where a contact found by <see cref="ConvexSweep"/> lies on the target's surface.</summary>
    internal static class ContactFeatures
    {
        /// <summary>
        /// The surface point of the contact: on the target's supporting feature in direction <paramref name="normal"/>,
        /// at the middle of its overlap with the probe's supporting feature in the opposite direction (a face-on-face
        /// landing reports the middle of the shared span), lifted onto the rounded surface. Features count as faces when
        /// within 1e-3 rad of perpendicular to the normal, so a normal a hair off a face still finds that face; the point
        /// is then placed on the target's own edge, never farther from its surface than float noise.
        /// </summary>
        internal static Vector2 Point(
            ReadOnlySpan<Vector2> target, int targetCount, float targetRadius,
            ReadOnlySpan<Vector2> probe, int probeCount, Vector2 centre, Vector2 normal)
        {
            var tangent = new Vector2(-normal.Y, normal.X);
            Support(target, targetCount, Vector2.Zero, normal, tangent, out Vector2 aLoPoint, out Vector2 aHiPoint);
            Support(probe, probeCount, centre, -normal, tangent, out Vector2 bLoPoint, out Vector2 bHiPoint);
            float aLo = Vector2.Dot(aLoPoint, tangent), aHi = Vector2.Dot(aHiPoint, tangent);
            float bLo = Vector2.Dot(bLoPoint, tangent), bHi = Vector2.Dot(bHiPoint, tangent);
            float lo = Math.Max(aLo, bLo);
            float hi = Math.Min(aHi, bHi);
            float along = lo <= hi ? 0.5f * (lo + hi) : (aHi < bLo ? aHi : aLo);
            float w = aHi > aLo ? Math.Clamp((along - aLo) / (aHi - aLo), 0f, 1f) : 0f;
            return aLoPoint + w * (aHiPoint - aLoPoint) + targetRadius * normal;
        }

        // The supporting feature of offset + points in direction n: the vertices within 1e-3 rad (times the shape's extent) of
        // the farthest, returned as the two with the smallest and largest coordinate along tangent.
        static void Support(
            ReadOnlySpan<Vector2> points, int count, Vector2 offset, Vector2 n, Vector2 tangent, out Vector2 lo, out Vector2 hi)
        {
            float top = float.NegativeInfinity, extent = 0f;
            for (int i = 0; i < count; i++)
            {
                top = Math.Max(top, Vector2.Dot(offset + points[i], n));
                extent = Math.Max(extent, Vector2.Distance(points[i], points[0]));
            }

            float eps = 1e-3f * extent + 1e-6f * (1f + Math.Abs(top));
            float uLo = float.PositiveInfinity, uHi = float.NegativeInfinity;
            lo = hi = offset + points[0];
            for (int i = 0; i < count; i++)
            {
                Vector2 p = offset + points[i];
                if (Vector2.Dot(p, n) >= top - eps)
                {
                    float u = Vector2.Dot(p, tangent);
                    if (u < uLo)
                    {
                        uLo = u;
                        lo = p;
                    }

                    if (u > uHi)
                    {
                        uHi = u;
                        hi = p;
                    }
                }
            }
        }
    }
}
