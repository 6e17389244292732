using System;

namespace UnityEditor
{
    // Scripting Reference: InitializeOnLoadAttribute. Unity runs the class's static constructor when the Editor loads scripts;
    // the twin has no domain load, so the constructor runs at the class's first use (as C# does).
    [AttributeUsage(AttributeTargets.Class)]
    public partial class InitializeOnLoadAttribute : Attribute
    {
    }
}
