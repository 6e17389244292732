using System;
using System.Collections.Generic;
using NVector2 = System.Numerics.Vector2;

namespace UnityTwin
{
    /// <summary>
    /// Splits one closed path of a PolygonCollider2D into convex polygons Box2D 2.4.1 accepts (at most 8 vertices each):
    /// a convex path of up to 8 points is one polygon; any other simple path is ear-clipped into triangles, and triangles
    /// sharing a diagonal are merged while the union stays convex and within 8 vertices (Hertel–Mehlhorn). For a path that is
    /// not simple (two of its edges cross) false is returned, with what ear clipping made of it (it stops where no ear is left).
    /// </summary>
    internal static class PolygonDecomposition
    {
        /// <summary>Box2D 2.4.1's <c>b2_maxPolygonVertices</c>.</summary>
        internal const int MaxVertices = 8;
        const float k_Weld = 1e-5f;

        /// <summary>Adds the convex pieces of <paramref name="path"/> to <paramref name="pieces"/>; false when the path is not simple.</summary>
        internal static bool Decompose(IReadOnlyList<NVector2> path, List<NVector2[]> pieces)
        {
            var points = new List<NVector2>(path.Count);
            foreach (NVector2 p in path)
            {
                if (points.Count == 0 || NVector2.DistanceSquared(points[points.Count - 1], p) > k_Weld * k_Weld)
                    points.Add(p);
            }
            while (points.Count > 1 && NVector2.DistanceSquared(points[0], points[points.Count - 1]) <= k_Weld * k_Weld)
                points.RemoveAt(points.Count - 1);
            if (points.Count < 3)
                return true;
            double area = 0.0;
            for (int i = 0; i < points.Count; i++)
                area += Cross(points[i], points[(i + 1) % points.Count]);
            if (Math.Abs(area) < 1e-9)
                return true; // no area: nothing Box2D could build
            if (area < 0.0)
                points.Reverse(); // counter-clockwise from here on
            bool crosses = EdgesCross(points);
            if (!crosses && points.Count <= MaxVertices && IsConvex(points))
            {
                pieces.Add(points.ToArray());
                return true;
            }
            var polygons = new List<List<int>>();
            bool simple = EarClip(points, polygons) && !crosses;
            Merge(points, polygons);
            foreach (List<int> polygon in polygons)
            {
                var piece = new NVector2[polygon.Count];
                for (int i = 0; i < piece.Length; i++)
                    piece[i] = points[polygon[i]];
                pieces.Add(piece);
            }
            return simple;
        }

        static double Cross(NVector2 a, NVector2 b) => (double)a.X * b.Y - (double)a.Y * b.X;

        // Twice the signed area of triangle (a, b, c): positive when counter-clockwise.
        static double Turn(NVector2 a, NVector2 b, NVector2 c) => Cross(b - a, c - b);

        static bool IsConvex(List<NVector2> polygon)
        {
            for (int i = 0; i < polygon.Count; i++)
            {
                if (Turn(polygon[i], polygon[(i + 1) % polygon.Count], polygon[(i + 2) % polygon.Count]) < -1e-9)
                    return false;
            }
            return true;
        }

        // True when two edges that are not neighbours share a point (the path is not simple).
        static bool EdgesCross(List<NVector2> points)
        {
            int n = points.Count;
            for (int i = 0; i < n; i++)
            {
                NVector2 a = points[i], b = points[(i + 1) % n];
                for (int j = i + 2; j < n; j++)
                {
                    if (i == 0 && j == n - 1)
                        continue; // the closing edge neighbours the first
                    NVector2 c = points[j], d = points[(j + 1) % n];
                    double d1 = Turn(a, b, c), d2 = Turn(a, b, d), d3 = Turn(c, d, a), d4 = Turn(c, d, b);
                    if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
                        return true;
                }
            }
            return false;
        }

        static bool EarClip(List<NVector2> points, List<List<int>> triangles)
        {
            var ring = new List<int>(points.Count);
            for (int i = 0; i < points.Count; i++)
                ring.Add(i);
            while (ring.Count > 3)
            {
                int ear = -1;
                for (int i = 0; i < ring.Count && ear < 0; i++)
                {
                    if (IsEar(points, ring, i))
                        ear = i;
                }
                if (ear < 0)
                    return false;
                int n = ring.Count;
                triangles.Add(new List<int> { ring[(ear + n - 1) % n], ring[ear], ring[(ear + 1) % n] });
                ring.RemoveAt(ear);
            }
            if (Turn(points[ring[0]], points[ring[1]], points[ring[2]]) > 1e-12)
                triangles.Add(ring);
            return true;
        }

        // Vertex i of the ring is an ear: it turns left and no other ring vertex lies in (or on) its triangle.
        static bool IsEar(List<NVector2> points, List<int> ring, int i)
        {
            int n = ring.Count;
            NVector2 a = points[ring[(i + n - 1) % n]], b = points[ring[i]], c = points[ring[(i + 1) % n]];
            if (Turn(a, b, c) <= 1e-12)
                return false;
            for (int k = 0; k < n; k++)
            {
                if (k == i || k == (i + 1) % n || k == (i + n - 1) % n)
                    continue;
                NVector2 p = points[ring[k]];
                if (p == a || p == b || p == c)
                    continue;
                if (Turn(a, b, p) >= 0.0 && Turn(b, c, p) >= 0.0 && Turn(c, a, p) >= 0.0)
                    return false;
            }
            return true;
        }

        // Hertel–Mehlhorn: join two pieces across a shared diagonal while the union is convex and has at most MaxVertices.
        static void Merge(List<NVector2> points, List<List<int>> polygons)
        {
            bool merged = true;
            while (merged)
            {
                merged = false;
                for (int i = 0; i < polygons.Count && !merged; i++)
                {
                    for (int j = i + 1; j < polygons.Count && !merged; j++)
                    {
                        List<int> union = Join(polygons[i], polygons[j]);
                        if (union == null || union.Count > MaxVertices)
                            continue;
                        var vertices = new List<NVector2>(union.Count);
                        foreach (int v in union)
                            vertices.Add(points[v]);
                        if (!IsConvex(vertices))
                            continue;
                        polygons[i] = union;
                        polygons.RemoveAt(j);
                        merged = true;
                    }
                }
            }
        }

        // The union of two counter-clockwise pieces sharing the edge a→b in p and b→a in q; null when they share none.
        static List<int> Join(List<int> p, List<int> q)
        {
            for (int i = 0; i < p.Count; i++)
            {
                int a = p[i], b = p[(i + 1) % p.Count];
                for (int j = 0; j < q.Count; j++)
                {
                    if (q[j] != b || q[(j + 1) % q.Count] != a)
                        continue;
                    var union = new List<int>(p.Count + q.Count - 2);
                    for (int k = 0; k < p.Count; k++)
                        union.Add(p[(i + 1 + k) % p.Count]); // b ... a
                    for (int k = 2; k < q.Count; k++)
                        union.Add(q[(j + k) % q.Count]); // q's vertices after a, up to before b
                    return union;
                }
            }
            return null;
        }
    }
}
