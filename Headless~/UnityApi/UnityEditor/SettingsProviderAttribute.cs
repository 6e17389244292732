using System;

namespace UnityEditor
{
    // Scripting Reference: SettingsProviderAttribute (on a static method returning a SettingsProvider).
    [AttributeUsage(AttributeTargets.Method)]
    public sealed partial class SettingsProviderAttribute : Attribute
    {
        public SettingsProviderAttribute() { }
    }
}
