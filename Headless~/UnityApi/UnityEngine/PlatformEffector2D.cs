using System;

namespace UnityEngine
{
    // Scripting Reference: PlatformEffector2D (defaults: useOneWay true, surfaceArc 180, rotationalOffset 0). Queries do not consult
    // effectors; the package applies the one-way rule itself.
    // Twin: in each Box2D PreSolve, a contact between a collider with usedByEffector and another collider (on a layer in the
    // collider mask) is disabled when its normal (platform → other) is more than surfaceArc/2 from the solid direction
    // TransformVector(sin(−offset°), cos(−offset°), 0).normalized (the direction Unity's own effector gizmo draws), surfaceArc
    // clamped to [0.5, 360]; a contact disabled once stays disabled until it ends, so a body passing up through the platform is
    // not pushed out halfway.
    public sealed partial class PlatformEffector2D : Effector2D
    {
        public bool useOneWay { get; set; } = true;
        public float surfaceArc { get; set; } = 180f;
        public float rotationalOffset { get; set; }

        internal Vector2 SolidDirection
        {
            get
            {
                double radians = -rotationalOffset * (Math.PI / 180.0);
                Vector3 v = transform.TransformVector(new Vector3((float)Math.Sin(radians), (float)Math.Cos(radians), 0f));
                return new Vector2(v.x, v.y).normalized;
            }
        }

        internal float ClampedArc => Math.Max(0.5f, Math.Min(360f, surfaceArc));
    }
}
