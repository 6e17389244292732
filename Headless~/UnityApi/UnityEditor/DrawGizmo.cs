using System;

namespace UnityEditor
{
    // Scripting Reference: DrawGizmo. Unity calls only static methods (ComponentType, GizmoType) that carry it, in the states
    // drawOptions names.
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
    public sealed partial class DrawGizmo : Attribute
    {
        public Type drawnType;
        public GizmoType drawOptions;

        public DrawGizmo(GizmoType gizmo) => drawOptions = gizmo;

        public DrawGizmo(GizmoType gizmo, Type drawnGizmoType)
        {
            drawnType = drawnGizmoType;
            drawOptions = gizmo;
        }
    }
}
