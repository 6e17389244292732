namespace UnityEngine
{
    // Scripting Reference: Mesh. Assigning triangles recalculates the bounds. Twin: the arrays are kept as given.
    public sealed partial class Mesh : Object
    {
        public Mesh() { }
        public Vector3[] vertices { get; set; } = new Vector3[0];
        public int[] triangles { get; set; } = new int[0];
        public Color[] colors { get; set; } = new Color[0];
    }
}
