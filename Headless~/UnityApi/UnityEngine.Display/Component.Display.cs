namespace UnityEngine
{
    // Scripting Reference: Component.GetComponentInParent (the rest is in UnityEngine/Component.cs). Searches this GameObject,
    // then its parents; Unity's default skips inactive GameObjects.
    public partial class Component
    {
        public T GetComponentInParent<T>()
        {
            for (Transform t = transform; t != null; t = t.m_Parent)
            {
                if (!t.gameObject.activeInHierarchy)
                    continue;
                T found = t.gameObject.GetComponent<T>();
                if (found != null)
                    return found;
            }
            return default;
        }
    }
}
