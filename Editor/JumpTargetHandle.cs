using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // A handle on the previewed jump's target that a designer drags in the Scene view (Edit mode, Preview Jump on): the planned
    // arc follows while dragging. Writes through a SerializedObject made only when the handle moves, so Undo, prefab overrides
    // and scene dirtying work.
    internal static class JumpTargetHandle
    {
        const float k_HandleSize = 0.1f; // fraction of HandleUtility.GetHandleSize

        static readonly Handles.CapFunction s_Cap = Handles.CircleHandleCap; // cached: a method group would allocate a delegate per event

        public static void Draw(LandingPredictor predictor)
        {
            if (predictor == null || !predictor.PreviewJump || Application.isPlaying)
                return;
            Vector2 launch = JumpPlanGizmo.LaunchPosition(predictor);
            Vector2 target = launch + predictor.PreviewJumpTarget;
            var position = new Vector3(target.x, target.y, predictor.transform.position.z);

            Color saved = Handles.color;
            try
            {
                Handles.color = JumpPlanPalette.Planned.ToUnity();
                EditorGUI.BeginChangeCheck();
                Vector3 moved = Handles.FreeMoveHandle(position, HandleUtility.GetHandleSize(position) * k_HandleSize, Vector3.zero, s_Cap);
                if (EditorGUI.EndChangeCheck())
                    Apply(predictor, new Vector2(moved.x, moved.y) - launch);
            }
            finally
            {
                Handles.color = saved;
            }
        }

        static void Apply(LandingPredictor predictor, Vector2 offset)
        {
            using (var serialized = new SerializedObject(predictor))
            {
                SerializedProperty property = serialized.FindProperty(PredictorFieldNames.PreviewJumpTarget);
                if (property == null)
                    return;
                property.vector2Value = offset;
                serialized.ApplyModifiedProperties();
            }
        }
    }
}
