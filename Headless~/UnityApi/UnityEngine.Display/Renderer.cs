namespace UnityEngine
{
    // Scripting Reference: Renderer. Twin: nothing is rendered; the state is kept for tests and image tools.
    public partial class Renderer : Component
    {
        public bool enabled { get; set; } = true;
    }
}
