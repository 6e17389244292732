using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Tests
{
    /// <summary>
    /// A test-only point caster over one open polyline of ground. Each edge a→b is solid on its right, so its normal is the
    /// left perpendicular of b − a (up for an edge running toward +X). The ray–edge intersection is closed form; an edge is
    /// reported only when the sweep moves against its normal (exact-sweep rule). Counts casts to check the ref passing.
    /// </summary>
    struct PolylineGroundCaster : ISegmentCaster
    {
        readonly Vector2[] m_Vertices;

        public int CastCount;

        public PolylineGroundCaster(params Vector2[] vertices)
        {
            m_Vertices = vertices;
            CastCount = 0;
        }

        public bool SupportsProbe => true;

        public bool Cast(in SweepQuery query, out CastHit hit)
        {
            CastCount++;
            hit = default;
            if (m_Vertices == null)
                return false;

            // Start p, motion r, edge a + u·s: p + t·r = a + u·s  ⇒  t = (a − p) × s / (r × s),  u = (a − p) × r / (r × s).
            double px = query.Start.X, py = query.Start.Y;
            double rx = query.End.X - px, ry = query.End.Y - py;
            double bestT = double.PositiveInfinity;
            int bestEdge = -1;
            for (int i = 0; i + 1 < m_Vertices.Length; i++)
            {
                double ax = m_Vertices[i].X, ay = m_Vertices[i].Y;
                double sx = m_Vertices[i + 1].X - ax, sy = m_Vertices[i + 1].Y - ay;
                double nx = -sy, ny = sx;
                if (rx * nx + ry * ny >= 0.0)
                    continue; // not moving into the edge's solid side
                double denom = rx * sy - ry * sx;
                if (denom == 0.0)
                    continue;
                double qx = ax - px, qy = ay - py;
                double t = (qx * sy - qy * sx) / denom;
                double u = (qx * ry - qy * rx) / denom;
                if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0 && t < bestT)
                {
                    bestT = t;
                    bestEdge = i;
                }
            }

            if (bestEdge < 0)
                return false;
            Vector2 edge = m_Vertices[bestEdge + 1] - m_Vertices[bestEdge];
            Vector2 normal = Vector2.Normalize(new Vector2(-edge.Y, edge.X));
            var point = new Vector2((float)(px + bestT * rx), (float)(py + bestT * ry));
            hit = new CastHit(point, normal, point, (float)bestT, 100 + bestEdge, false);
            return true;
        }
    }
}
