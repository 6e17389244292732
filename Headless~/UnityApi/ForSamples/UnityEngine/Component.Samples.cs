using System.Collections.Generic;

namespace UnityEngine
{
    // Scripting Reference: Component.GetComponentsInChildren<T>() (the rest is in UnityEngine/Component.cs). Searches this
    // GameObject and its descendants depth first; Unity's default (includeInactive false) skips inactive GameObjects.
    public partial class Component
    {
        public T[] GetComponentsInChildren<T>()
        {
            var found = new List<T>();
            CollectInChildren(transform, found);
            return found.ToArray();
        }

        static void CollectInChildren<T>(Transform t, List<T> found)
        {
            if (!t.gameObject.activeInHierarchy)
                return;
            t.gameObject.CollectComponents(found);
            foreach (Transform child in t.m_Children)
                CollectInChildren(child, found);
        }
    }
}
