using System;
using System.Collections.Generic;
using Touchdown.Box2D;
using UnityTwin;
using NVector2 = System.Numerics.Vector2;

namespace UnityEngine
{
    // Scripting Reference: PolygonCollider2D (paths of local points, each a closed outline; points is path 0).
    // Twin: starts with no path (the Editor, not the component, gives a new one its default outline). Each path, through the
    // transform and offset, becomes convex Box2D polygons with Box2D's 0.01 skin (UnityTwin.PolygonDecomposition: one polygon for
    // a convex path of up to 8 points, otherwise ear-clipped triangles merged into convex pieces of up to 8). Every path is solid
    // on its own: a path inside another is not cut out as a hole. A path whose edges cross logs one error and builds only the
    // pieces clipped before the crossing. SetPath beyond pathCount adds the paths up to it; a negative index, or GetPath beyond
    // pathCount, throws ArgumentOutOfRangeException.
    public sealed partial class PolygonCollider2D : Collider2D
    {
        readonly List<Vector2[]> m_Paths = new List<Vector2[]>();

        public Vector2[] points
        {
            get => m_Paths.Count > 0 ? (Vector2[])m_Paths[0].Clone() : new Vector2[0];
            set => SetPath(0, value);
        }

        public int pathCount
        {
            get => m_Paths.Count;
            set
            {
                int count = Math.Max(0, value);
                while (m_Paths.Count > count)
                    m_Paths.RemoveAt(m_Paths.Count - 1);
                while (m_Paths.Count < count)
                    m_Paths.Add(new Vector2[0]);
                Rebuild();
            }
        }

        public int GetTotalPointCount()
        {
            int total = 0;
            foreach (Vector2[] path in m_Paths)
                total += path.Length;
            return total;
        }

        public Vector2[] GetPath(int index) => (Vector2[])m_Paths[CheckedIndex(index, true)].Clone();

        public int GetPath(int index, List<Vector2> points)
        {
            if (points == null)
                throw new ArgumentNullException(nameof(points));
            points.Clear();
            points.AddRange(m_Paths[CheckedIndex(index, true)]);
            return points.Count;
        }

        public void SetPath(int index, Vector2[] points)
        {
            if (points == null)
                throw new ArgumentNullException(nameof(points));
            CheckedIndex(index, false);
            while (m_Paths.Count <= index)
                m_Paths.Add(new Vector2[0]);
            m_Paths[index] = (Vector2[])points.Clone();
            Rebuild();
        }

        public void SetPath(int index, List<Vector2> points)
        {
            if (points == null)
                throw new ArgumentNullException(nameof(points));
            SetPath(index, points.ToArray());
        }

        int CheckedIndex(int index, bool mustExist)
        {
            if (index < 0 || (mustExist && index >= m_Paths.Count))
                throw new ArgumentOutOfRangeException(nameof(index), index, $"Path index {index} is outside the collider's {m_Paths.Count} paths.");
            return index;
        }

        internal override void BuildShapes(List<B2ShapeDef> shapes)
        {
            var world = new List<NVector2>();
            var pieces = new List<NVector2[]>();
            for (int p = 0; p < m_Paths.Count; p++)
            {
                world.Clear();
                foreach (Vector2 local in m_Paths[p])
                {
                    Vector3 w = transform.TransformPoint(local + offset);
                    world.Add(new NVector2(w.x, w.y));
                }
                if (!PolygonDecomposition.Decompose(world, pieces))
                    LogCapture.Add(LogKind.Error, $"Twin: path {p} of PolygonCollider2D '{name}' crosses itself; only part of it collides.", this);
            }
            foreach (NVector2[] piece in pieces)
                shapes.Add(B2ShapeDef.Polygon(piece));
        }
    }
}
