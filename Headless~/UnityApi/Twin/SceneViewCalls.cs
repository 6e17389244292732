using System;
using UnityEngine;
using Event = UnityEngine.Event;

namespace UnityTwin
{
    /// <summary>One emulated Scene-view repaint: <c>SceneView.beforeSceneGui</c> in a Repaint event, then the gizmos drawn in it.</summary>
    public static class SceneViewCalls
    {
        static readonly UnityEditor.SceneView s_View = new UnityEditor.SceneView();

        /// <summary>Raises <c>SceneView.beforeSceneGui</c> during a Repaint event, then runs <paramref name="drawGizmos"/> (the gizmo calls of this repaint).</summary>
        public static void Repaint(Action drawGizmos)
        {
            Event saved = Event.current;
            Event.current = new Event { type = EventType.Repaint };
            try
            {
                UnityEditor.SceneView.RaiseBeforeSceneGui(s_View);
            }
            finally
            {
                Event.current = saved;
            }
            drawGizmos();
        }
    }
}
