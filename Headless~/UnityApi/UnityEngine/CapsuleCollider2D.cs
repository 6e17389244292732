using System;
using System.Collections.Generic;
using Touchdown.Box2D;
using NVector2 = System.Numerics.Vector2;

namespace UnityEngine
{
    // Scripting Reference: CapsuleCollider2D (default size 0.5 × 1, Vertical).
    // Twin: Box2D 2.4 has no capsule shape, so a capsule is the exact union of three fixtures: a circle at each end of its
    // segment (radius = half the width, no skin, like a CircleCollider2D) and, between them, a box whose core is 0.01 narrower on
    // each side so that with Box2D's 0.01 polygon skin its sides lie on the capsule's. A capsule too short for a segment is one circle.
    public sealed partial class CapsuleCollider2D : Collider2D
    {
        Vector2 m_Size = new Vector2(0.5f, 1f);
        CapsuleDirection2D m_Direction = CapsuleDirection2D.Vertical;

        public Vector2 size { get => m_Size; set { m_Size = value; Rebuild(); } }
        public CapsuleDirection2D direction { get => m_Direction; set { m_Direction = value; Rebuild(); } }

        internal override void BuildShapes(List<B2ShapeDef> shapes)
        {
            Vector3 scale = transform.lossyScale;
            float w = m_Size.x * Math.Abs(scale.x), h = m_Size.y * Math.Abs(scale.y);
            if (!(w > 0f) || !(h > 0f))
                return;
            bool vertical = m_Direction == CapsuleDirection2D.Vertical;
            float r = 0.5f * (vertical ? w : h);
            float half = Math.Max(0f, 0.5f * (vertical ? h : w) - r);
            Vector3 centre = transform.TransformPoint(offset);
            Vector3 axis = transform.rotation.Rotate(vertical ? Vector3.up : new Vector3(1f, 0f, 0f));
            Vector3 side = transform.rotation.Rotate(vertical ? new Vector3(1f, 0f, 0f) : Vector3.up);
            var c = new NVector2(centre.x, centre.y);
            var a = new NVector2(axis.x, axis.y);
            var s = new NVector2(side.x, side.y);
            if (half <= 0f)
            {
                shapes.Add(B2ShapeDef.Circle(c, r));
                return;
            }
            shapes.Add(B2ShapeDef.Circle(c + a * half, r));
            shapes.Add(B2ShapeDef.Circle(c - a * half, r));
            float core = r - B2ShapeDef.PolygonRadius;
            if (core > B2ShapeDef.PolygonRadius)
                shapes.Add(B2ShapeDef.Polygon(new[] { c - a * half - s * core, c - a * half + s * core, c + a * half + s * core, c + a * half - s * core }));
        }
    }
}
