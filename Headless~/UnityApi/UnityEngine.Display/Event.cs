namespace UnityEngine
{
    // Scripting Reference: Event (IMGUI events). Twin: null outside a (recorded) GUI or gizmo pass.
    public sealed partial class Event
    {
        static Event s_Current;
        EventType m_Type = EventType.Ignore;

        public static Event current { get => s_Current; set => s_Current = value; }
        public EventType type { get => m_Type; set => m_Type = value; }
    }
}
