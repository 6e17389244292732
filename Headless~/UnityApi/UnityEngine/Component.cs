using System.Collections.Generic;

namespace UnityEngine
{
    // Scripting Reference: Component.
    public partial class Component : Object
    {
        internal GameObject m_GameObject;

        public Transform transform => m_GameObject != null ? m_GameObject.transform : null;
        public GameObject gameObject => m_GameObject;
        public T GetComponent<T>() => m_GameObject != null ? m_GameObject.GetComponent<T>() : default;
        public bool TryGetComponent<T>(out T component)
        {
            component = GetComponent<T>();
            return component != null && !(component is Object o && !IsAlive(o));
        }
        public void GetComponents<T>(List<T> results)
        {
            results.Clear();
            if (m_GameObject != null)
                m_GameObject.CollectComponents(results);
        }

        // Called by GameObject.AddComponent once the component is attached, before Awake (physics components join the world here).
        internal virtual void OnAttached()
        {
        }

        // Called when the component is destroyed or its GameObject is (physics components leave the world here).
        internal virtual void OnDetached()
        {
        }

        // Called when the GameObject's activeInHierarchy changes (physics components enable or disable their fixtures here).
        internal virtual void OnActivationChanged()
        {
        }

        internal override void DestroyNow()
        {
            if (m_Destroyed)
                return;
            if (this is Transform)
            {
                m_GameObject?.DestroyNow(); // destroying a Transform destroys its GameObject in Unity too (it is an error there)
                return;
            }
            if (this is MonoBehaviour behaviour)
                UnityTwin.Messages.BeforeDestroy(behaviour);
            OnDetached();
            m_GameObject?.RemoveComponent(this);
            base.DestroyNow();
        }
    }
}
