namespace UnityEngine
{
    // Scripting Reference: LayerMask.LayerToName (the rest is in UnityEngine/LayerMask.cs). Twin: Unity's built-in layer names.
    public partial struct LayerMask
    {
        static readonly string[] s_BuiltIn = { "Default", "TransparentFX", "Ignore Raycast", "", "Water", "UI" };

        public static string LayerToName(int layer) => layer >= 0 && layer < s_BuiltIn.Length ? s_BuiltIn[layer] : "";
    }
}
