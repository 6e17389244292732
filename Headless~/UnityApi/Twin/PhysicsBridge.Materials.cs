using Touchdown.Box2D;
using UnityEngine;

namespace UnityTwin
{
    // Materials: before every step each fixture gets its collider's friction and bounciness (Collider2D.Friction/Bounciness:
    // its sharedMaterial, else its Rigidbody2D's, else 0.4 and 0) and Physics2D's bounce threshold as Box2D's restitution
    // threshold, so a material edited after it was assigned, or a threshold set after the fixtures were built, takes effect
    // as in Unity. Box2D 2.4.1 mixes a contact's friction as √(f₁·f₂) and its restitution as max(r₁, r₂).
    internal static partial class PhysicsBridge
    {
        static void ApplyMaterials()
        {
            float threshold = Physics2D.s_BounceThreshold;
            foreach (Collider2D c in s_Colliders)
            {
                float friction = c.Friction, bounciness = c.Bounciness;
                foreach (B2Fixture f in c.m_Fixtures)
                    f.SetMaterial(friction, bounciness, threshold);
            }
        }
    }
}
