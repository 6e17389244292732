namespace UnityEngine
{
    // Scripting Reference: MeshFilter.
    public sealed partial class MeshFilter : Component
    {
        public Mesh sharedMesh { get; set; }
    }
}
