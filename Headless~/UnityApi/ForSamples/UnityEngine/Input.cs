namespace UnityEngine
{
    // Scripting Reference: Input (the legacy Input Manager; throws in Unity when only the Input System is active).
    // Twin: keys are pressed by tests through UnityTwin.Keys.
    public partial class Input
    {
        public static bool GetKey(KeyCode key) => UnityTwin.Keys.IsHeld(key);
        public static bool GetKeyDown(KeyCode key) => UnityTwin.Keys.WentDown(key);
    }
}
