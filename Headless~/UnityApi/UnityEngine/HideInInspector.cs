using System;

namespace UnityEngine
{
    // Scripting Reference: HideInInspector (no AttributeUsage in Unity's declaration). The twin's inspector draws nothing, so
    // it only marks the field.
    public sealed partial class HideInInspector : Attribute
    {
    }
}
