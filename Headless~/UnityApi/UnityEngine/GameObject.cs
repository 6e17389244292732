using System;
using System.Collections.Generic;

namespace UnityEngine
{
    // Scripting Reference: GameObject. Twin: a new GameObject is a root of the one loaded scene; AddComponent adds the
    // [RequireComponent] types first, then sends Awake and OnEnable at once (when active), Start before the next update.
    public sealed partial class GameObject : Object
    {
        readonly List<Component> m_Components = new List<Component>();
        readonly Transform m_Transform;
        int m_Layer;

        public GameObject(string name)
        {
            this.name = name;
            m_Transform = new Transform { m_GameObject = this };
            m_Components.Add(m_Transform);
            UnityTwin.SceneGraph.Register(this);
        }
        public Transform transform => m_Transform;
        public int layer
        {
            get => m_Layer;
            set
            {
                if (value < 0 || value > 31)
                    throw new ArgumentException("A game object can only be in one layer. The layer needs to be in the range [0...31]");
                m_Layer = value;
                UnityTwin.PhysicsBridge.LayerChanged(this);
            }
        }
        public SceneManagement.Scene scene => m_Destroyed ? default : UnityTwin.OtherPhysicsScene.SceneOf(this);
        public T AddComponent<T>() where T : Component => (T)AddComponent(typeof(T));

        internal Component AddComponent(Type type)
        {
            foreach (RequireComponent require in type.GetCustomAttributes(typeof(RequireComponent), true))
            {
                foreach (Type required in require.Types)
                {
                    if (required != null && FindComponent(required) == null)
                        AddComponent(required);
                }
            }
            var component = (Component)Activator.CreateInstance(type, true);
            component.name = name;
            component.m_GameObject = this;
            m_Components.Add(component);
            component.OnAttached();
            if (component is MonoBehaviour behaviour)
                UnityTwin.Messages.Added(behaviour);
            return component;
        }

        public T GetComponent<T>()
        {
            foreach (Component c in m_Components)
            {
                if (c is T t && !c.m_Destroyed)
                    return t;
            }
            return default;
        }

        internal Component FindComponent(Type type)
        {
            foreach (Component c in m_Components)
            {
                if (type.IsInstanceOfType(c) && !c.m_Destroyed)
                    return c;
            }
            return null;
        }

        internal void CollectComponents<T>(List<T> results)
        {
            foreach (Component c in m_Components)
            {
                if (c is T t && !c.m_Destroyed)
                    results.Add(t);
            }
        }

        internal IReadOnlyList<Component> Components => m_Components;

        internal void RemoveComponent(Component component) => m_Components.Remove(component);

        internal override void DestroyNow()
        {
            if (m_Destroyed)
                return;
            Transform t = m_Transform;
            for (int i = t.m_Children.Count - 1; i >= 0; i--)
                t.m_Children[i].gameObject.DestroyNow();
            for (int i = m_Components.Count - 1; i >= 0; i--)
            {
                if (!(m_Components[i] is Transform))
                    m_Components[i].DestroyNow();
            }
            t.SetParentInternal(null);
            UnityTwin.SceneGraph.Unregister(this);
            t.m_Destroyed = true;
            base.DestroyNow();
        }
    }
}
