using System;
using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// Physics2D queries ignore effectors, so the casters apply PlatformEffector2D's one-way rule themselves: a contact counts only
    /// when its normal (surface → body) lies within the effector's surface arc.
    /// </summary>
    internal static class OneWayPlatformRule
    {
        const float k_ArcTolerance = 1e-4f; // cosine slack at the edge of the arc, so a contact on the edge stays solid

        /// <summary>True when <paramref name="collider"/> is driven by an enabled one-way PlatformEffector2D that acts on <paramref name="bodyLayer"/>.</summary>
        public static bool Applies(Collider2D collider, int bodyLayer, out PlatformEffector2D effector)
        {
            effector = null;
            if (!collider.usedByEffector || !collider.TryGetComponent(out effector) || !effector.enabled || !effector.useOneWay)
                return false;
            // An effector whose collider mask leaves out the body's layer does not act on it: the platform is solid.
            return !effector.useColliderMask || (effector.colliderMask & (1 << bodyLayer)) != 0;
        }

        /// <summary>Narrowest and widest surface arc (degrees) Unity's PlatformEffector2D works with; other values are clamped.</summary>
        const float k_MinArc = 0.5f, k_MaxArc = 360f;

        /// <summary>True when a contact with this normal comes from the open side (outside the surface arc).</summary>
        public static bool PassesThrough(PlatformEffector2D effector, Vector2 normal)
        {
            // The solid side: surfaceArc degrees (clamped to [0.5, 360]) around the direction Unity's own effector gizmo draws,
            // TransformVector(sin(−offset), cos(−offset), 0).normalized: the local up turned counter-clockwise by rotationalOffset,
            // then through the transform's rotation AND scale, so a mirrored or non-uniformly scaled platform turns it as drawn.
            double offset = -effector.rotationalOffset * (Math.PI / 180.0);
            Vector3 local = new Vector3((float)Math.Sin(offset), (float)Math.Cos(offset), 0f);
            Vector2 surfaceUp = ((Vector2)effector.transform.TransformVector(local)).normalized;
            float arc = effector.surfaceArc;
            arc = float.IsNaN(arc) ? k_MaxArc : Math.Max(k_MinArc, Math.Min(k_MaxArc, arc));
            double halfArc = 0.5 * arc * (Math.PI / 180.0);
            return Vector2.Dot(normal, surfaceUp) < Math.Cos(halfArc) - k_ArcTolerance;
        }
    }
}
