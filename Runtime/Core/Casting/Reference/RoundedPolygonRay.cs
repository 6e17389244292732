using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Ray against a convex polygon grown by a radius, in closed form: the rounded polygon's boundary is its edges pushed out
    /// along their outward normals plus a circle arc at every vertex, so the first entry is the earliest of those pieces.
    /// Coordinates are relative to the ray origin; used by <see cref="ConvexSweep"/>.
    /// </summary>
    internal static class RoundedPolygonRay
    {
        /// <summary>
        /// First entry of the ray t·<paramref name="d"/>, t in [0, <paramref name="maxT"/>], into polygon <paramref name="m"/>
        /// grown by <paramref name="radius"/>; the origin must lie outside it (within float noise of it counts as touching at
        /// t = 0). When <paramref name="strict"/> (exact mode),
        /// grazing contacts whose depth stays within float noise are dropped: a face approached by no more than that over the
        /// whole sweep, a vertex circle the ray's line barely enters, and, for a sharp polygon, a corner from which the ray runs
        /// along or away from the neighbouring face (a box sliding along a chain must not catch the next segment's end).
        /// </summary>
        internal static bool Cast(
            ReadOnlySpan<Vector2> m, int count, bool proper, float radius, Vector2 d, float maxT, bool strict,
            out float t, out Vector2 normal)
        {
            bool found = false;
            t = maxT;
            normal = default;
            float dLength = d.Length();
            if (count >= 2)
            {
                // Faces in double: on a long edge the vertices are far from the origin while the edge passes close to it,
                // and float products of those large coordinates would swamp the small distance that decides the hit.
                double dx = d.X, dy = d.Y;
                for (int i = 0; i < count; i++)
                {
                    Vector2 v = m[i];
                    Vector2 w = m[i + 1 == count ? 0 : i + 1];
                    double ex = (double)w.X - v.X, ey = (double)w.Y - v.Y;
                    double len = Math.Sqrt(ex * ex + ey * ey);
                    if (!(len > 0.0))
                        continue;

                    // Face pushed out by radius along its outward normal n: the ray reaches it at t = s / (−d·n).
                    double nx = ey / len, ny = -ex / len;
                    double dn = dx * nx + dy * ny;
                    double s = -(v.X * nx + v.Y * ny) - radius;
                    // Noise from the point of the edge nearest the origin, not its far vertices.
                    double k = Math.Max(0.0, Math.Min(1.0, -(v.X * ex + v.Y * ey) / (len * len)));
                    float tol = Noise(new Vector2((float)(v.X + k * ex), (float)(v.Y + k * ey)), dLength);
                    if (!(dn < 0.0) || s < -tol || (strict && -dn <= tol))
                        continue;

                    // An origin within noise behind the face (the caller found it just clear) touches it at once.
                    double tt = Math.Max(s, 0.0) / -dn;
                    double along = ((tt * dx - v.X) * ex + (tt * dy - v.Y) * ey) / len; // world units from v toward the far end
                    if (tt > t || along < -tol || along > len + tol)
                        continue;

                    var n = new Vector2((float)nx, (float)ny);
                    if (strict && proper && radius == 0f && (along <= tol || along >= len - tol) &&
                        !(Vector2.Dot(d, NeighbourNormal(m, count, i, along <= tol)) < -tol))
                    {
                        continue;
                    }

                    t = (float)tt;
                    normal = n;
                    found = true;
                }
            }

            float a = dLength * dLength;
            if (radius > 0f && a > 0f)
            {
                for (int i = 0; i < count; i++)
                {
                    // |t·d − v|² = R²  ⇒  a·t² − 2·h·t + c = 0 with h = d·v, c = |v|² − R². The discriminant
                    // h² − a·c equals a·R² − (d × v)², which is evaluated that way to avoid cancelling two huge terms on long
                    // sweeps; the entry root, written t = c / (h + √disc), stays accurate when the ray grazes or starts close.
                    Vector2 v = m[i];
                    float h = Vector2.Dot(d, v);
                    float c = Vector2.Dot(v, v) - radius * radius;
                    float cross = d.X * v.Y - d.Y * v.X;
                    float disc = a * radius * radius - cross * cross;
                    if (!(h > 0f) || disc < 0f)
                        continue;

                    // Depth of the ray's line inside this circle: R − (distance from the centre to the line).
                    if (strict && radius - Math.Abs(cross) / dLength <= Noise(v, dLength))
                        continue;

                    float tt = Math.Max(c, 0f) / (h + (float)Math.Sqrt(disc)); // c ≤ 0 only within noise of the circle: touching now
                    if (tt <= t && InVertexArc(m, count, i, tt * d - v, Noise(v, dLength)))
                    {
                        Vector2 offset = tt * d - v;
                        float len = offset.Length();
                        t = tt;
                        normal = len > 0f ? offset / len : -d / dLength;
                        found = true;
                    }
                }
            }

            return found;
        }

        // True when the circle point v + offset lies on the rounded boundary's arc at vertex i, not under a neighbouring
        // face (those are hit as faces, with their exact normal); tol widens the arc so faces and arcs overlap, leaving no gap.
        static bool InVertexArc(ReadOnlySpan<Vector2> m, int count, int i, Vector2 offset, float tol)
        {
            if (count < 2)
                return true;

            Vector2 v = m[i];
            Vector2 before = v - m[i == 0 ? count - 1 : i - 1];
            Vector2 after = m[i + 1 == count ? 0 : i + 1] - v;
            return Vector2.Dot(offset, before) >= -tol * before.Length() && Vector2.Dot(offset, after) <= tol * after.Length();
        }

        // Outward unit normal of the edge before (atStart) or after edge i, skipping zero-length edges.
        static Vector2 NeighbourNormal(ReadOnlySpan<Vector2> m, int count, int i, bool atStart)
        {
            for (int step = 1; step < count; step++)
            {
                int j = atStart ? (i - step + count) % count : (i + step) % count;
                Vector2 e = m[j + 1 == count ? 0 : j + 1] - m[j];
                float len = e.Length();
                if (len > 0f)
                    return new Vector2(e.Y / len, -e.X / len);
            }

            return default;
        }

        // Float noise (world units) of quantities built from v and a sweep of length dLength: a few ulps, with margin.
        static float Noise(Vector2 v, float dLength) => 1e-6f * (1f + dLength + Math.Abs(v.X) + Math.Abs(v.Y));
    }
}
