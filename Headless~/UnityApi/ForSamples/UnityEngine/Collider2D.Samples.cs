namespace UnityEngine
{
    // Scripting Reference: Collider2D, members only the sample uses (the type is declared in ../../UnityEngine/Collider2D.cs).
    // Twin: the material's friction and bounciness go to the fixtures (Box2D mixes friction as √(f₁f₂), restitution as the maximum).
    public partial class Collider2D
    {
        PhysicsMaterial2D m_SharedMaterial;

        public PhysicsMaterial2D sharedMaterial { get => m_SharedMaterial; set { m_SharedMaterial = value; Rebuild(); } }

        internal float Friction => m_SharedMaterial != null ? m_SharedMaterial.friction : 0.4f;

        internal float Bounciness => m_SharedMaterial != null ? m_SharedMaterial.bounciness : 0f;
    }
}
