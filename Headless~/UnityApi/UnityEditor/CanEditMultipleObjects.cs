using System;

namespace UnityEditor
{
    // Scripting Reference: CanEditMultipleObjects.
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = false, Inherited = false)]
    public sealed partial class CanEditMultipleObjects : Attribute
    {
        public CanEditMultipleObjects() { }
    }
}
