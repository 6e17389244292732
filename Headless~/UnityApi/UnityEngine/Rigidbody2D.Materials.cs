namespace UnityEngine
{
    // Scripting Reference: Rigidbody2D, the members contact sequences read (same in 2022.3 and 6000.0.11).
    public sealed partial class Rigidbody2D
    {
        public PhysicsMaterial2D sharedMaterial { get => throw null; set => throw null; }
    }
}
