using UnityEngine;
using Event = UnityEngine.Event;

namespace UnityTwin
{
    /// <summary>What the Unity Editor does to scripts outside play: Reset from the inspector menu, OnValidate after an edit.</summary>
    public static class EditorCalls
    {
        /// <summary>What <c>Application.isPlaying</c> returns (true unless a test emulates Edit mode).</summary>
        public static bool IsPlaying { get; set; } = true;

        /// <summary>What <c>HandleUtility.GetHandleSize</c> returns (world units): the twin's Scene view does not zoom.</summary>
        public static float HandleSize { get; set; } = 1f;

        /// <summary>
        /// Calls a static [DrawGizmo] method as the Scene view does for a component, inside a Repaint event, with Gizmos and
        /// Handles state as Unity leaves it (white, identity). Returns what the method drew.
        /// </summary>
        public static System.Collections.Generic.List<DrawCall> DrawGizmo(System.Reflection.MethodInfo method, Component component, int gizmoType)
        {
            DrawRecorder.Clear();
            Gizmos.ResetState();
            UnityEditor.Handles.ResetState();
            Event saved = Event.current;
            Event.current = new Event { type = EventType.Repaint };
            try
            {
                object type = System.Enum.ToObject(method.GetParameters()[1].ParameterType, gizmoType);
                method.Invoke(null, new object[] { component, type });
            }
            finally
            {
                Event.current = saved;
            }
            return new System.Collections.Generic.List<DrawCall>(DrawRecorder.Calls);
        }

        /// <summary>Sends Reset, as the inspector's Reset menu (and adding the component in Edit mode) does.</summary>
        /// <returns>False when the script has no Reset.</returns>
        public static bool Reset(MonoBehaviour behaviour) => Messages.Send(behaviour, "Reset");

        /// <summary>Sends OnValidate, as the Editor does after a serialized value changed.</summary>
        /// <returns>False when the script has no OnValidate.</returns>
        public static bool OnValidate(MonoBehaviour behaviour) => Messages.Send(behaviour, "OnValidate");
    }
}
