using System;
using System.Collections.Generic;
using Touchdown.Box2D;
using NVector2 = System.Numerics.Vector2;

namespace UnityEngine
{
    // Scripting Reference: CircleCollider2D (default radius 0.5). Twin: one Box2D circle (no skin); the radius scales by the
    // larger of |lossyScale.x| and |lossyScale.y|.
    public sealed partial class CircleCollider2D : Collider2D
    {
        float m_Radius = 0.5f;

        public float radius { get => m_Radius; set { m_Radius = value; Rebuild(); } }

        internal override void BuildShapes(List<B2ShapeDef> shapes)
        {
            Vector3 scale = transform.lossyScale;
            float r = m_Radius * Math.Max(Math.Abs(scale.x), Math.Abs(scale.y));
            Vector3 c = transform.TransformPoint(offset);
            if (r > 0f)
                shapes.Add(B2ShapeDef.Circle(new NVector2(c.x, c.y), r));
        }
    }
}
