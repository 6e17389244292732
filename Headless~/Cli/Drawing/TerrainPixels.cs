using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>The terrain as drawn, in pixels: filled polygons, circles (centre, radius) and edge polylines; answers "is this rectangle on terrain?".</summary>
    internal sealed class TerrainPixels
    {
        /// <summary>Pixels an edge line counts as wide when a rectangle is tested against it (half the 3 px stroke plus clearance).</summary>
        const float k_EdgeClearance = 4f;

        public readonly List<Vector2[]> Solids = new List<Vector2[]>();
        public readonly List<Vector3> Circles = new List<Vector3>();
        public readonly List<Vector2[]> Edges = new List<Vector2[]>();

        /// <summary>How much terrain the rectangle covers: the number of its 7 × 4 sample points (edges and inside) on a solid or by an edge line.</summary>
        public int Covered(float left, float top, float width, float height)
        {
            int count = 0;
            for (int i = 0; i <= 6; i++)
            {
                for (int j = 0; j <= 3; j++)
                {
                    var p = new Vector2(left + width * i / 6f, top + height * j / 3f);
                    if (IsOnTerrain(p)) count++;
                }
            }
            return count;
        }

        bool IsOnTerrain(Vector2 p)
        {
            foreach (Vector3 c in Circles)
                if (Vector2.Distance(p, new Vector2(c.X, c.Y)) <= c.Z + k_EdgeClearance) return true;
            foreach (Vector2[] solid in Solids)
                if (Inside(solid, p) || NearLine(solid, true, p)) return true;
            foreach (Vector2[] edge in Edges)
                if (NearLine(edge, false, p)) return true;
            return false;
        }

        // Even-odd rule: a ray toward +x crosses the boundary an odd number of times from inside.
        static bool Inside(Vector2[] polygon, Vector2 p)
        {
            bool inside = false;
            for (int i = 0, j = polygon.Length - 1; i < polygon.Length; j = i++)
            {
                Vector2 a = polygon[i], b = polygon[j];
                if ((a.Y > p.Y) != (b.Y > p.Y) && p.X < a.X + (p.Y - a.Y) * (b.X - a.X) / (b.Y - a.Y)) inside = !inside;
            }
            return inside;
        }

        static bool NearLine(Vector2[] points, bool closed, Vector2 p)
        {
            int segments = closed ? points.Length : points.Length - 1;
            for (int i = 0; i < segments; i++)
            {
                Vector2 a = points[i], b = points[(i + 1) % points.Length], ab = b - a;
                float t = ab.LengthSquared() > 0 ? System.Math.Clamp(Vector2.Dot(p - a, ab) / ab.LengthSquared(), 0f, 1f) : 0f;
                if (Vector2.Distance(p, a + ab * t) <= k_EdgeClearance) return true;
            }
            return false;
        }
    }
}
