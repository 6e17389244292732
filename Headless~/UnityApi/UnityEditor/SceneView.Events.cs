using System;

namespace UnityEditor
{
    // Scripting Reference: SceneView.beforeSceneGui, "the event issued when the OnGUI method is called", before the Scene view
    // draws. Twin: raised by UnityTwin.SceneViewCalls.Repaint for each emulated Scene-view repaint.
    public partial class SceneView
    {
        public static event Action<SceneView> beforeSceneGui;

        internal static void RaiseBeforeSceneGui(SceneView view) => beforeSceneGui?.Invoke(view);
    }
}
