using System;
using System.Collections.Generic;
using Touchdown.Box2D;
using NVector2 = System.Numerics.Vector2;

namespace UnityEngine
{
    // Scripting Reference: BoxCollider2D (default size 1 × 1, edgeRadius 0). Twin: one Box2D polygon (the four transformed
    // corners) whose skin is edgeRadius + Box2D's polygon radius 0.01 (= Physics2D.defaultContactOffset's default).
    public sealed partial class BoxCollider2D : Collider2D
    {
        Vector2 m_Size = new Vector2(1f, 1f);
        float m_EdgeRadius;

        public Vector2 size { get => m_Size; set { m_Size = value; Rebuild(); } }
        public float edgeRadius { get => m_EdgeRadius; set { m_EdgeRadius = value; Rebuild(); } }

        internal override void BuildShapes(List<B2ShapeDef> shapes)
        {
            float hx = 0.5f * m_Size.x, hy = 0.5f * m_Size.y;
            if (!(hx > 0f) || !(hy > 0f))
                return;
            Vector2 o = offset;
            var corners = new NVector2[4];
            Vector2[] local = { new Vector2(o.x - hx, o.y - hy), new Vector2(o.x + hx, o.y - hy), new Vector2(o.x + hx, o.y + hy), new Vector2(o.x - hx, o.y + hy) };
            for (int i = 0; i < 4; i++)
            {
                Vector3 w = transform.TransformPoint(local[i]);
                corners[i] = new NVector2(w.x, w.y);
            }
            shapes.Add(B2ShapeDef.Polygon(corners, Math.Max(0f, m_EdgeRadius) + B2ShapeDef.PolygonRadius));
        }
    }
}
