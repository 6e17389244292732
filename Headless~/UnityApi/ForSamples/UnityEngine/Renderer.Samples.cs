namespace UnityEngine
{
    // Scripting Reference: Renderer, members only the sample uses (the type is declared in ../../UnityEngine.Display/Renderer.cs).
    public partial class Renderer
    {
        public Material sharedMaterial { get; set; }
        public int sortingOrder { get; set; }
    }
}
