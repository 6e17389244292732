using UnityEngine;

namespace UnityEditor
{
    // Scripting Reference: Handles. Line drawing returns at once unless Event.current.type is Repaint.
    // FreeMoveHandle's overload with a rotation is obsolete from 2022.1 and not declared.
    public sealed partial class Handles
    {
        static Color s_Color = Color.white;
        static Matrix4x4 s_Matrix = Matrix4x4.identity;

        // Twin: Handles draw (and are recorded) only while Event.current is a Repaint event, as in Unity.
        static bool Repainting => Event.current != null && Event.current.type == EventType.Repaint;

        internal static void ResetState()
        {
            s_Color = Color.white;
            s_Matrix = Matrix4x4.identity;
        }

        public delegate void CapFunction(int controlID, Vector3 position, Quaternion rotation, float size, EventType eventType);

        public static Color color { get => s_Color; set => s_Color = value; }
        public static Matrix4x4 matrix { get => s_Matrix; set => s_Matrix = value; }

        public static void DrawLine(Vector3 p1, Vector3 p2) { if (Repainting) UnityTwin.DrawRecorder.Line(UnityTwin.DrawSource.Handles, s_Matrix.MultiplyPoint(p1), s_Matrix.MultiplyPoint(p2), s_Color); }
        public static void DrawLine(Vector3 p1, Vector3 p2, float thickness) => DrawLine(p1, p2);
        public static void DrawWireDisc(Vector3 center, Vector3 normal, float radius) { if (Repainting) UnityTwin.DrawRecorder.Disc(s_Matrix.MultiplyPoint(center), radius, s_Color); }
        public static void DrawWireDisc(Vector3 center, Vector3 normal, float radius, float thickness) => DrawWireDisc(center, normal, radius);

        public static void Label(Vector3 position, string text) => Label(position, text, (GUIStyle)null);
        public static void Label(Vector3 position, GUIContent content) => Label(position, content?.text, (GUIStyle)null);
        public static void Label(Vector3 position, string text, GUIStyle style) { if (Repainting) UnityTwin.DrawRecorder.Label(s_Matrix.MultiplyPoint(position), text, style != null ? style.normal.textColor : s_Color); }
        public static void Label(Vector3 position, GUIContent content, GUIStyle style) => Label(position, content?.text, style);

        public static Vector3 FreeMoveHandle(Vector3 position, float size, Vector3 snap, CapFunction capFunction) => position;
        public static Vector3 FreeMoveHandle(int controlID, Vector3 position, float size, Vector3 snap, CapFunction capFunction) => position;
        public static void DotHandleCap(int controlID, Vector3 position, Quaternion rotation, float size, EventType eventType) { }
        public static void CircleHandleCap(int controlID, Vector3 position, Quaternion rotation, float size, EventType eventType) { }
    }
}
