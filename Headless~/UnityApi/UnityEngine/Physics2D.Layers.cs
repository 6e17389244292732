namespace UnityEngine
{
    // Scripting Reference: Physics2D.IgnoreLayerCollision / GetIgnoreLayerCollision (every version 2022.3-6000.x; Unity declares
    // the two-argument overload beside the one with ignore, whose default is true). Twin: Box2D filter bits (UnityTwin.LayerMatrix);
    // the matrix applies to triggers too, queries are filtered by their own layer masks only. A layer outside 0-31 throws
    // ArgumentOutOfRangeException.
    public partial class Physics2D
    {
        public static void IgnoreLayerCollision(int layer1, int layer2) => IgnoreLayerCollision(layer1, layer2, true);
        public static void IgnoreLayerCollision(int layer1, int layer2, bool ignore) => UnityTwin.LayerMatrix.Set(layer1, layer2, ignore);
        public static bool GetIgnoreLayerCollision(int layer1, int layer2) => UnityTwin.LayerMatrix.IsIgnored(layer1, layer2);
    }
}
