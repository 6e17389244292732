namespace UnityEngine
{
    // Scripting Reference: Collider2D, members only the sample uses (the type is declared in ../../UnityEngine/Collider2D.cs).
    // Twin: the material's friction and bounciness go to the fixtures (Box2D mixes friction as √(f₁f₂), restitution as the maximum).
    public partial class Collider2D
    {
        PhysicsMaterial2D m_SharedMaterial;

        public PhysicsMaterial2D sharedMaterial { get => m_SharedMaterial; set { m_SharedMaterial = value; Rebuild(); } }

        // Without its own material a collider uses its Rigidbody2D's (Rigidbody2D.sharedMaterial), else the defaults.
        PhysicsMaterial2D EffectiveMaterial => m_SharedMaterial != null ? m_SharedMaterial : m_Attached != null ? m_Attached.sharedMaterial : null;

        internal float Friction => EffectiveMaterial != null ? EffectiveMaterial.friction : 0.4f;

        internal float Bounciness => EffectiveMaterial != null ? EffectiveMaterial.bounciness : 0f;
    }
}
