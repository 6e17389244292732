using UnityEngine;

namespace UnityEditor
{
    // Scripting Reference: HandleUtility. Twin: a fixed Scene view, so a handle's size is the same everywhere
    // (UnityTwin.EditorCalls.HandleSize world units, default 1).
    public sealed partial class HandleUtility
    {
        public static float GetHandleSize(Vector3 position) => UnityTwin.EditorCalls.HandleSize;
    }
}
