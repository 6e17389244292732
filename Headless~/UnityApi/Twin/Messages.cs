using System;
using System.Collections.Generic;
using System.Reflection;
using UnityEngine;

namespace UnityTwin
{
    /// <summary>
    /// Finds MonoBehaviour messages by name (any visibility, inherited too) and sends them as Unity does: Awake and OnEnable when
    /// a component is added to an active GameObject, OnEnable/OnDisable when activation changes, OnDisable then OnDestroy when
    /// destroyed. An exception thrown by a message is logged as an error (Unity's behaviour) and stops only that message.
    /// </summary>
    public static class Messages
    {
        static readonly Dictionary<(Type, string), MethodInfo> s_Methods = new Dictionary<(Type, string), MethodInfo>();
        static readonly List<MonoBehaviour> s_Behaviours = new List<MonoBehaviour>();
        static readonly object[] s_OneArgument = new object[1];
        static int s_Sequence;
        static bool s_OrderDirty;

        /// <summary>Every live MonoBehaviour, sorted by [DefaultExecutionOrder] and then by when it was added.</summary>
        internal static List<MonoBehaviour> Behaviours
        {
            get
            {
                if (s_OrderDirty)
                {
                    s_Behaviours.Sort((a, b) =>
                    {
                        int order = OrderOf(a.GetType()).CompareTo(OrderOf(b.GetType()));
                        return order != 0 ? order : a.m_Sequence.CompareTo(b.m_Sequence);
                    });
                    s_OrderDirty = false;
                }
                return s_Behaviours;
            }
        }

        /// <summary>The execution order Unity gives a script type: its [DefaultExecutionOrder], else 0.</summary>
        public static int OrderOf(Type type)
        {
            var attribute = (DefaultExecutionOrder)Attribute.GetCustomAttribute(type, typeof(DefaultExecutionOrder), true);
            return attribute != null ? attribute.order : 0;
        }

        /// <summary>True when <paramref name="behaviour"/>'s type (or a base) declares the message <paramref name="name"/>.</summary>
        public static bool Has(MonoBehaviour behaviour, string name) => Find(behaviour.GetType(), name) != null;

        /// <summary>Sends a parameterless message if the script has it. Returns false when it has none.</summary>
        public static bool Send(MonoBehaviour behaviour, string name)
        {
            MethodInfo method = Find(behaviour.GetType(), name);
            if (method == null)
                return false;
            Invoke(behaviour, method, method.GetParameters().Length == 0 ? null : new object[method.GetParameters().Length]);
            return true;
        }

        /// <summary>Sends a message with one argument (a collision); a message declared without parameters gets none.</summary>
        internal static void Send(MonoBehaviour behaviour, string name, object argument)
        {
            MethodInfo method = Find(behaviour.GetType(), name);
            if (method == null)
                return;
            if (method.GetParameters().Length == 0)
            {
                Invoke(behaviour, method, null);
                return;
            }
            s_OneArgument[0] = argument;
            Invoke(behaviour, method, s_OneArgument);
        }

        internal static void Added(MonoBehaviour behaviour)
        {
            behaviour.m_Sequence = ++s_Sequence;
            s_Behaviours.Add(behaviour);
            s_OrderDirty = true;
            if (!behaviour.gameObject.activeInHierarchy)
                return;
            Awake(behaviour);
            if (behaviour.isActiveAndEnabled && !behaviour.m_EnabledSent)
            {
                behaviour.m_EnabledSent = true;
                Send(behaviour, "OnEnable");
            }
        }

        internal static void EnabledChanged(Behaviour behaviour)
        {
            if (behaviour is MonoBehaviour mono)
                Refresh(mono);
            else
                PhysicsBridge.ActivationChanged(behaviour);
        }

        internal static void ChangeActivation(GameObject root, Action change)
        {
            change();
            var below = new List<Component>();
            Collect(root.transform, below);
            foreach (Component component in below)
            {
                if (component is MonoBehaviour mono)
                    Refresh(mono);
                component.OnActivationChanged();
            }
        }

        internal static void BeforeDestroy(MonoBehaviour behaviour)
        {
            if (behaviour.m_EnabledSent)
            {
                behaviour.m_EnabledSent = false;
                Send(behaviour, "OnDisable");
            }
            if (behaviour.m_Awoken)
                Send(behaviour, "OnDestroy");
            s_Behaviours.Remove(behaviour);
        }

        internal static void Clear()
        {
            s_Behaviours.Clear();
            s_OrderDirty = false;
        }

        static void Refresh(MonoBehaviour behaviour)
        {
            if (behaviour.m_Destroyed || behaviour.gameObject == null)
                return;
            if (behaviour.gameObject.activeInHierarchy)
                Awake(behaviour);
            bool active = behaviour.isActiveAndEnabled;
            if (active && !behaviour.m_EnabledSent)
            {
                behaviour.m_EnabledSent = true;
                Send(behaviour, "OnEnable");
            }
            else if (!active && behaviour.m_EnabledSent)
            {
                behaviour.m_EnabledSent = false;
                Send(behaviour, "OnDisable");
            }
        }

        static void Awake(MonoBehaviour behaviour)
        {
            if (behaviour.m_Awoken)
                return;
            behaviour.m_Awoken = true;
            Send(behaviour, "Awake");
        }

        static void Collect(Transform t, List<Component> into)
        {
            foreach (Component c in t.gameObject.Components)
            {
                if (!(c is Transform))
                    into.Add(c);
            }
            foreach (Transform child in t.m_Children)
                Collect(child, into);
        }

        static MethodInfo Find(Type type, string name)
        {
            if (s_Methods.TryGetValue((type, name), out MethodInfo cached))
                return cached;
            MethodInfo found = null;
            for (Type t = type; t != null && t != typeof(MonoBehaviour); t = t.BaseType)
            {
                foreach (MethodInfo m in t.GetMethods(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly))
                {
                    if (m.Name == name && m.GetParameters().Length <= 1)
                    {
                        found = m;
                        break;
                    }
                }
                if (found != null)
                    break;
            }
            s_Methods[(type, name)] = found;
            return found;
        }

        static void Invoke(MonoBehaviour behaviour, MethodInfo method, object[] arguments)
        {
            try
            {
                method.Invoke(behaviour, arguments);
            }
            catch (TargetInvocationException e) when (e.InnerException != null)
            {
                LogCapture.Add(LogKind.Exception, e.InnerException.ToString(), behaviour);
            }
        }
    }
}
