using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // Edit mode has no simulation step to move dragged colliders into the physics world, so the gizmos that predict there sync
    // transforms first, but at most once per Scene-view repaint however many predictors draw: beforeSceneGui (raised before the
    // Scene view draws) marks a repaint as pending, and the first gizmo of that repaint syncs. Play mode never syncs here (the
    // simulation does it).
    [InitializeOnLoad]
    internal static class EditModePhysicsSync
    {
        static bool s_Pending = true;

        static EditModePhysicsSync() => SceneView.beforeSceneGui += OnBeforeSceneGui;

        static void OnBeforeSceneGui(SceneView view)
        {
            Event current = Event.current;
            if (current != null && current.type == EventType.Repaint)
                s_Pending = true;
        }

        public static void SyncOncePerRepaint()
        {
            if (Application.isPlaying || !s_Pending)
                return;
            s_Pending = false;
            Physics2D.SyncTransforms();
        }
    }
}
