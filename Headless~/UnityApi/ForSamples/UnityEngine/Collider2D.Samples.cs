namespace UnityEngine
{
    // Scripting Reference: Collider2D, members only the sample uses (the type is declared in ../../UnityEngine/Collider2D.cs).
    // Twin: the material's friction and bounciness go to the fixtures (Twin/PhysicsBridge.Materials.cs).
    public partial class Collider2D
    {
        PhysicsMaterial2D m_SharedMaterial;

        public PhysicsMaterial2D sharedMaterial { get => m_SharedMaterial; set { m_SharedMaterial = value; Rebuild(); } }
    }
}
