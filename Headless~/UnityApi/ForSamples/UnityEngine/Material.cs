namespace UnityEngine
{
    // Scripting Reference: Material.
    public partial class Material : Object
    {
        public Material(Shader shader) { Shader = shader; }

        internal Shader Shader { get; }
    }
}
