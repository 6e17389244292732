using UnityEngine;

namespace UnityEditor
{
    // Scripting Reference: EditorStyles (valid inside OnGUI only).
    public sealed partial class EditorStyles
    {
        public static GUIStyle label { get; } = new GUIStyle();
        public static GUIStyle boldLabel { get; } = new GUIStyle();
    }
}
