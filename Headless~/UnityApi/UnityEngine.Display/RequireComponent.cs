using System;

namespace UnityEngine
{
    // Scripting Reference: RequireComponent. Twin: AddComponent adds the required types first.
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true, Inherited = true)]
    public sealed partial class RequireComponent : Attribute
    {
        internal readonly Type[] Types;
        public RequireComponent(Type requiredComponent) { Types = new[] { requiredComponent }; }
        public RequireComponent(Type requiredComponent, Type requiredComponent2) { Types = new[] { requiredComponent, requiredComponent2 }; }
        public RequireComponent(Type requiredComponent, Type requiredComponent2, Type requiredComponent3) { Types = new[] { requiredComponent, requiredComponent2, requiredComponent3 }; }
    }
}
