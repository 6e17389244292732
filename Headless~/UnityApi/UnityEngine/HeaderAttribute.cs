using System;

namespace UnityEngine
{
    // Scripting Reference: HeaderAttribute. Fields only in 2022.3; fields and properties from 6000.0.
#if UNITYAPI_6000
    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Property, Inherited = true, AllowMultiple = true)]
#else
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = true)]
#endif
    public partial class HeaderAttribute : PropertyAttribute
    {
        public HeaderAttribute(string header) { }
    }
}
