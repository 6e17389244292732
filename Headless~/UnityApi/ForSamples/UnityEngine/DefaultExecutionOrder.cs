using System;

namespace UnityEngine
{
    // Scripting Reference: DefaultExecutionOrder. Twin: UnityTwin.Messages sorts every update by it (then by creation).
    [AttributeUsage(AttributeTargets.Class)]
    public partial class DefaultExecutionOrder : Attribute
    {
        readonly int m_Order;
        public DefaultExecutionOrder(int order) { m_Order = order; }
        public int order => m_Order;
    }
}
