using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // The LandingPredictor inspector: the default field list (tooltips and ranges stay on the fields; the settings struct's fields
    // are drawn inline, under their own headers, as if they were the component's), plus only what attributes cannot say: setup warnings next to the field they concern, a read-only live readout in Play mode, and in the Scene view a
    // handle that drags the editor-only preview launch velocity and one that drags the previewed jump's target.
    [CustomEditor(typeof(LandingPredictor)), CanEditMultipleObjects]
    internal sealed class LandingPredictorEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            serializedObject.Update();
            Object[] inspected = targets;
            SetupHelpBoxes.Begin(inspected);
            SetupHelpBoxes.DrawBeforeFields();
            SerializedProperty property = serializedObject.GetIterator();
            bool enterChildren = true;
            while (property.NextVisible(enterChildren))
            {
                string path = property.propertyPath;
                enterChildren = path == PredictorFieldNames.Settings;
                if (enterChildren)
                    continue; // its fields come next, drawn one by one
                using (new EditorGUI.DisabledScope(path == PredictorFieldNames.Script))
                    EditorGUILayout.PropertyField(property, true);
                SetupHelpBoxes.DrawAfterField(path);
            }
            SetupHelpBoxes.DrawUnplaced();
            serializedObject.ApplyModifiedProperties();

            if (Application.isPlaying && inspected.Length == 1)
                LiveReadout.Draw((LandingPredictor)target);
        }

        // The live readout follows the body every frame while playing.
        public override bool RequiresConstantRepaint() => Application.isPlaying;

        // A Unity message (found by name): only the single `target` may be used here, never targets or serializedObject.
        void OnSceneGUI()
        {
            PreviewVelocityHandle.Draw((LandingPredictor)target);
            JumpTargetHandle.Draw((LandingPredictor)target);
        }
    }
}
