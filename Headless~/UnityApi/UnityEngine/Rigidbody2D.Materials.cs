namespace UnityEngine
{
    // Scripting Reference: Rigidbody2D, the members contact sequences read (same in 2022.3 and 6000.0.11).
    // Twin: the material of every attached collider that has none of its own (Collider2D.Friction/Bounciness); setting it
    // rebuilds their fixtures.
    public sealed partial class Rigidbody2D
    {
        PhysicsMaterial2D m_SharedMaterial;

        public PhysicsMaterial2D sharedMaterial
        {
            get => m_SharedMaterial;
            set
            {
                m_SharedMaterial = value;
                var colliders = new Collider2D[attachedColliderCount];
                int count = GetAttachedColliders(colliders);
                for (int i = 0; i < count; i++)
                    colliders[i].Rebuild();
            }
        }
    }
}
