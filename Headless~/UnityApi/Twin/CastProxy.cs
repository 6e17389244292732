using System;
using Touchdown.Box2D;
using UnityEngine;

namespace UnityTwin
{
    /// <summary>A cast shape as a Box2D distance proxy in world space: a circle (1 point), a capsule (its segment) or a box (4 corners), plus a radius.</summary>
    internal struct CastProxy
    {
        public Native.Proxy Proxy;
        public Vector2 Centre;

        public static unsafe CastProxy Circle(Vector2 centre, float radius)
        {
            var p = new CastProxy { Centre = centre };
            p.Proxy.Count = 1;
            p.Proxy.Radius = Math.Max(0f, radius);
            p.Proxy.V[0] = centre.x;
            p.Proxy.V[1] = centre.y;
            return p;
        }

        public static unsafe CastProxy Box(Vector2 centre, Vector2 size, float angleDegrees)
        {
            var p = new CastProxy { Centre = centre };
            double a = angleDegrees * (Math.PI / 180.0);
            float c = (float)Math.Cos(a), s = (float)Math.Sin(a);
            float hx = 0.5f * Math.Abs(size.x), hy = 0.5f * Math.Abs(size.y);
            for (int i = 0; i < 4; i++)
            {
                float x = i == 0 || i == 3 ? -hx : hx, y = i < 2 ? -hy : hy; // corners counter-clockwise from bottom left
                p.Proxy.V[2 * i] = centre.x + c * x - s * y;
                p.Proxy.V[2 * i + 1] = centre.y + s * x + c * y;
            }
            p.Proxy.Count = 4;
            return p;
        }

        // A capsule is a segment (its two cap centres) with the cap radius: exact in Box2D's distance routines.
        public static unsafe CastProxy Capsule(Vector2 centre, Vector2 size, CapsuleDirection2D direction, float angleDegrees)
        {
            bool vertical = direction == CapsuleDirection2D.Vertical;
            float w = Math.Abs(size.x), h = Math.Abs(size.y);
            float r = 0.5f * (vertical ? w : h);
            float half = Math.Max(0f, 0.5f * (vertical ? h : w) - r);
            double a = angleDegrees * (Math.PI / 180.0);
            float c = (float)Math.Cos(a), s = (float)Math.Sin(a);
            float ax = vertical ? -s : c, ay = vertical ? c : s; // the capsule's axis turned by the angle
            if (half <= 0f)
                return Circle(centre, r);
            var p = new CastProxy { Centre = centre };
            p.Proxy.V[0] = centre.x + ax * half;
            p.Proxy.V[1] = centre.y + ay * half;
            p.Proxy.V[2] = centre.x - ax * half;
            p.Proxy.V[3] = centre.y - ay * half;
            p.Proxy.Count = 2;
            p.Proxy.Radius = r;
            return p;
        }
    }
}
