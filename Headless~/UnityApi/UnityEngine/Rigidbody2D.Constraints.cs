using UnityTwin;

namespace UnityEngine
{
    // Scripting Reference: Rigidbody2D.constraints (default None; freezeRotation is its FreezeRotation flag) and
    // Rigidbody2D.IsTouching(Collider2D) (any collider attached to the body touching that collider at the last simulation step).
    // Twin: FreezeRotation is Box2D's fixed rotation. Box2D 2.4.1 has no position freeze: before each step the frozen component of
    // the linear velocity is zeroed, and after it the body is moved back along the frozen axis to where its centre of mass was,
    // with that velocity component zeroed again (PhysicsBridge.Constraints), so the body's motion along that axis is frozen.
    public sealed partial class Rigidbody2D
    {
        RigidbodyConstraints2D m_FrozenPosition;

        public RigidbodyConstraints2D constraints
        {
            get => m_FrozenPosition | (m_FreezeRotation ? RigidbodyConstraints2D.FreezeRotation : RigidbodyConstraints2D.None);
            set
            {
                m_FrozenPosition = value & RigidbodyConstraints2D.FreezePosition;
                m_FreezeRotation = (value & RigidbodyConstraints2D.FreezeRotation) != 0;
                ApplyParameters();
            }
        }

        public bool IsTouching(Collider2D collider) => PhysicsBridge.IsTouching(this, collider);

        internal RigidbodyConstraints2D FrozenPosition => m_FrozenPosition;
    }
}
