namespace UnityEngine
{
    // Scripting Reference: Behaviour. Twin: toggling enabled on an active MonoBehaviour sends OnEnable/OnDisable.
    public partial class Behaviour : Component
    {
        bool m_Enabled = true;

        public bool enabled
        {
            get => m_Enabled;
            set
            {
                if (m_Enabled == value)
                    return;
                bool wasActive = isActiveAndEnabled;
                m_Enabled = value;
                if (wasActive != isActiveAndEnabled)
                    UnityTwin.Messages.EnabledChanged(this);
            }
        }
        public bool isActiveAndEnabled => m_Enabled && m_GameObject != null && m_GameObject.activeInHierarchy && !m_Destroyed;
    }
}
