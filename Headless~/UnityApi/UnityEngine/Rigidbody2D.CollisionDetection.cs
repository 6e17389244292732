namespace UnityEngine
{
    // Scripting Reference: Rigidbody2D.collisionDetectionMode (every version 2022.3-6000.x; default Discrete).
    public sealed partial class Rigidbody2D
    {
        public CollisionDetectionMode2D collisionDetectionMode { get => throw null; set => throw null; }
    }
}
