using System;

namespace UnityEngine
{
    // Scripting Reference: Gizmos. DrawLineStrip/DrawLineList exist from 2022.2 (so in every 2022.3 and 6000.x release).
    // Twin: every segment is recorded in world space (through Gizmos.matrix) with Gizmos.color by UnityTwin.DrawRecorder.
    public sealed partial class Gizmos
    {
        static Color s_Color = Color.white;
        static Matrix4x4 s_Matrix = Matrix4x4.identity;

        public static Color color { get => s_Color; set => s_Color = value; }
        public static Matrix4x4 matrix { get => s_Matrix; set => s_Matrix = value; }
        public static void DrawLine(Vector3 from, Vector3 to) =>
            UnityTwin.DrawRecorder.Line(UnityTwin.DrawSource.Gizmos, s_Matrix.MultiplyPoint(from), s_Matrix.MultiplyPoint(to), s_Color);
        public static void DrawLineStrip(ReadOnlySpan<Vector3> points, bool looped)
        {
            for (int i = 0; i + 1 < points.Length; i++)
                DrawLine(points[i], points[i + 1]);
            if (looped && points.Length > 2)
                DrawLine(points[points.Length - 1], points[0]);
        }
        public static void DrawLineList(ReadOnlySpan<Vector3> points)
        {
            for (int i = 0; i + 1 < points.Length; i += 2)
                DrawLine(points[i], points[i + 1]);
        }

        internal static void ResetState()
        {
            s_Color = Color.white;
            s_Matrix = Matrix4x4.identity;
        }
    }
}
