namespace UnityEngine
{
    // Scripting Reference: GUIStyle.
    public sealed partial class GUIStyle
    {
        GUIStyleState m_Normal = new GUIStyleState();

        public GUIStyle() { }
        public GUIStyle(GUIStyle other)
        {
            if (other != null)
                m_Normal.textColor = other.normal.textColor;
        }
        public GUIStyleState normal { get => m_Normal; set => m_Normal = value ?? new GUIStyleState(); }
    }
}
