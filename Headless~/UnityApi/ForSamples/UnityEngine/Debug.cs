namespace UnityEngine
{
    // Scripting Reference: Debug. Twin: recorded by UnityTwin.LogCapture.
    public partial class Debug
    {
        public static void LogWarning(object message, Object context) => UnityTwin.LogCapture.Add(UnityTwin.LogKind.Warning, message, context);
    }
}
