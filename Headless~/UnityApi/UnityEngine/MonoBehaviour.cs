namespace UnityEngine
{
    // Scripting Reference: MonoBehaviour. Messages (Reset, OnValidate, FixedUpdate ...) are found by name, not declared here.
    // Twin: UnityTwin.Messages finds and sends them in Unity's order (see UnityTwin.PlayerLoop).
    public partial class MonoBehaviour : Behaviour
    {
        internal bool m_Awoken;
        internal bool m_Started;
        internal bool m_EnabledSent;
        internal int m_Sequence;
    }
}
