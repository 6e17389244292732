using Touchdown.Box2D;
using UnityEngine;

namespace UnityTwin
{
    // Materials: each fixture's friction and restitution come from its collider's sharedMaterial, else its Rigidbody2D's,
    // else Unity's default (friction 0.4, bounciness 0); the restitution threshold is Physics2D's bounce threshold. Box2D 2.4.1
    // mixes a contact's friction as √(f₁·f₂) and its restitution as max(r₁, r₂). Applied before every step, so a material
    // edited after it was assigned takes effect as in Unity.
    internal static partial class PhysicsBridge
    {
        static PhysicsMaterial2D MaterialOf(Collider2D collider)
        {
            if (collider.sharedMaterial != null)
                return collider.sharedMaterial;
            return collider.m_Attached != null ? collider.m_Attached.sharedMaterial : null;
        }

        internal static float FrictionOf(Collider2D collider)
        {
            PhysicsMaterial2D m = MaterialOf(collider);
            return m != null ? m.friction : 0.4f;
        }

        internal static float BouncinessOf(Collider2D collider)
        {
            PhysicsMaterial2D m = MaterialOf(collider);
            return m != null ? m.bounciness : 0f;
        }

        static void ApplyMaterials()
        {
            float threshold = Physics2D.s_BounceThreshold;
            foreach (Collider2D c in s_Colliders)
            {
                float friction = FrictionOf(c), bounciness = BouncinessOf(c);
                foreach (B2Fixture f in c.m_Fixtures)
                    f.SetMaterial(friction, bounciness, threshold);
            }
        }
    }
}
