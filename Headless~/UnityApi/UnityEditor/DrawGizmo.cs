using System;

namespace UnityEditor
{
    // Scripting Reference: DrawGizmo. Unity calls only static methods (ComponentType, GizmoType) that carry it.
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
    public sealed partial class DrawGizmo : Attribute
    {
        public DrawGizmo(GizmoType gizmo) { }
        public DrawGizmo(GizmoType gizmo, Type drawnGizmoType) { }
    }
}
