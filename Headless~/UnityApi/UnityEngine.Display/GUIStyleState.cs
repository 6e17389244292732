namespace UnityEngine
{
    // Scripting Reference: GUIStyleState.
    public partial class GUIStyleState
    {
        public Color textColor { get; set; } = new Color(0f, 0f, 0f, 1f);
    }
}
