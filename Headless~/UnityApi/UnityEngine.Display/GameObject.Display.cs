namespace UnityEngine
{
    // Scripting Reference: GameObject activation (the rest is in UnityEngine/GameObject.cs). Twin: activation changes send
    // Awake (first time), OnEnable and OnDisable to the MonoBehaviours below, and move colliders in or out of the physics world.
    public sealed partial class GameObject
    {
        bool m_ActiveSelf = true;

        public bool activeSelf => m_ActiveSelf;
        public bool activeInHierarchy
        {
            get
            {
                for (Transform t = m_Transform; t != null; t = t.m_Parent)
                {
                    if (!t.gameObject.m_ActiveSelf)
                        return false;
                }
                return !m_Destroyed;
            }
        }
        public void SetActive(bool value)
        {
            if (m_ActiveSelf == value)
                return;
            UnityTwin.Messages.ChangeActivation(this, () => m_ActiveSelf = value);
        }
    }
}
