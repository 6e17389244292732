using System.Collections.Generic;
using Touchdown.Box2D;
using NVector2 = System.Numerics.Vector2;

namespace UnityEngine
{
    // Scripting Reference: EdgeCollider2D (default points (−0.5, 0), (0.5, 0)).
    // Twin: one two-sided Box2D edge per segment (Unity's edges collide from both sides; Box2D 2.4's chains are one-sided), each
    // with Box2D's 0.01 skin; consecutive segments are not smoothed by ghost vertices.
    public sealed partial class EdgeCollider2D : Collider2D
    {
        Vector2[] m_Points = { new Vector2(-0.5f, 0f), new Vector2(0.5f, 0f) };

        public Vector2[] points
        {
            get => (Vector2[])m_Points.Clone();
            set
            {
                if (value == null || value.Length < 2)
                    return; // Unity rejects fewer than two points
                m_Points = (Vector2[])value.Clone();
                Rebuild();
            }
        }

        internal override void BuildShapes(List<B2ShapeDef> shapes)
        {
            for (int i = 0; i + 1 < m_Points.Length; i++)
            {
                Vector3 a = transform.TransformPoint(m_Points[i] + offset), b = transform.TransformPoint(m_Points[i + 1] + offset);
                if ((new Vector2(a.x, a.y) - new Vector2(b.x, b.y)).sqrMagnitude > 1e-10f)
                    shapes.Add(B2ShapeDef.Edge(new NVector2(a.x, a.y), new NVector2(b.x, b.y)));
            }
        }
    }
}
