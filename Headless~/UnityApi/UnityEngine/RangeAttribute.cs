using System;

namespace UnityEngine
{
    // Scripting Reference: RangeAttribute. Fields only in 2022.3; fields and properties from 6000.0.
#if UNITYAPI_6000
    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Property, Inherited = true, AllowMultiple = false)]
#else
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
#endif
    public sealed partial class RangeAttribute : PropertyAttribute
    {
        public RangeAttribute(float min, float max) { }
    }
}
