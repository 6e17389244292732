using System;

namespace UnityEngine
{
    // Scripting Reference: HelpURLAttribute.
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = false)]
    public partial class HelpURLAttribute : Attribute
    {
        public HelpURLAttribute(string url) { }
    }
}
