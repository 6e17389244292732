namespace UnityEngine
{
    // Scripting Reference: Debug.Log, Debug.DrawLine (used by the documentation's quick starts). Twin: recorded by UnityTwin.
    public partial class Debug
    {
        public static void Log(object message) => UnityTwin.LogCapture.Add(UnityTwin.LogKind.Log, message, null);
        public static void DrawLine(Vector3 start, Vector3 end) => UnityTwin.DrawRecorder.Line(UnityTwin.DrawSource.DebugDrawLine, start, end);
    }
}
