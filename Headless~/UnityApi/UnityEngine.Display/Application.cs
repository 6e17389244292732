namespace UnityEngine
{
    // Scripting Reference: Application. Twin: play mode unless a test switches it off (UnityTwin.EditorCalls.IsPlaying).
    public partial class Application
    {
        public static bool isPlaying => UnityTwin.EditorCalls.IsPlaying;
    }
}
