using System;

namespace UnityEngine
{
    // Scripting Reference: TooltipAttribute.
    [AttributeUsage(AttributeTargets.All, Inherited = true, AllowMultiple = false)]
    public partial class TooltipAttribute : PropertyAttribute
    {
        public TooltipAttribute(string tooltip) { }
    }
}
