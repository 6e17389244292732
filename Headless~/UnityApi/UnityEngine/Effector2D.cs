namespace UnityEngine
{
    // Scripting Reference: Effector2D (defaults: useColliderMask true, colliderMask every layer).
    public partial class Effector2D : Behaviour
    {
        public bool useColliderMask { get; set; } = true;
        public int colliderMask { get; set; } = ~0;
    }
}
