using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// The <see cref="ISurfaceMaterials"/> of a Unity prediction: maps a hit's surface id back to its Collider2D (through the
    /// cast context's log) and reads the material Unity's physics uses for it, the collider's <c>sharedMaterial</c>, else its
    /// Rigidbody2D's, else Unity's default (friction 0.4, bounciness 0).
    /// </summary>
    internal readonly struct ColliderMaterials : ISurfaceMaterials
    {
        readonly PhysicsCastContext m_Context;

        public ColliderMaterials(PhysicsCastContext context) => m_Context = context;

        // The bounce solver asks once per contact: the context records the contact's collider (GetContactCollider reads it back).
        public SurfaceMaterial GetMaterial(int surfaceId) => Of(m_Context?.RecordContact(surfaceId));

        /// <summary>The material of <paramref name="collider"/> (default for null), as Unity 2022.3 and 6000.0.11 mix it (Mean / Maximum).</summary>
        public static SurfaceMaterial Of(Collider2D collider)
        {
            if (collider == null)
                return SurfaceMaterial.Default;
            PhysicsMaterial2D material = collider.sharedMaterial;
            if (material == null && collider.attachedRigidbody != null)
                material = collider.attachedRigidbody.sharedMaterial;
            return material == null ? SurfaceMaterial.Default : new SurfaceMaterial(material.friction, material.bounciness);
        }
    }
}
