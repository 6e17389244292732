using System.Collections.Generic;
using UnityTwin;

namespace UnityEngine
{
    // Scripting Reference: Collider2D. Twin: Box2D fixtures on the attached Rigidbody2D's body (the nearest in this GameObject or a
    // parent), or on a static body of its own. Changing a property rebuilds the fixtures at once.
    public partial class Collider2D : Behaviour
    {
        bool m_IsTrigger;
        bool m_UsedByEffector;
        Vector2 m_Offset;
        internal readonly List<Touchdown.Box2D.B2Fixture> m_Fixtures = new List<Touchdown.Box2D.B2Fixture>();
        internal Rigidbody2D m_Attached;
        internal Touchdown.Box2D.B2Body m_OwnBody;
        internal Matrix4x4 m_BuiltMatrix;

        public bool isTrigger { get => m_IsTrigger; set { m_IsTrigger = value; Rebuild(); } }
        public bool usedByEffector { get => m_UsedByEffector; set => m_UsedByEffector = value; }
        public Vector2 offset { get => m_Offset; set { m_Offset = value; Rebuild(); } }
        public Rigidbody2D attachedRigidbody => m_Attached;
        public Vector2 ClosestPoint(Vector2 position) => PhysicsQueries.ClosestPoint(this, position);
        public bool IsTouching(Collider2D collider) => PhysicsBridge.IsTouching(this, collider);
        public int GetContacts(ContactPoint2D[] contacts) => PhysicsBridge.GetContacts(this, contacts);

        // The collider's Box2D shapes in world space (the bridge moves them into the host body's frame).
        internal virtual void BuildShapes(List<Touchdown.Box2D.B2ShapeDef> shapes)
        {
        }

        internal void Rebuild() => PhysicsBridge.Rebuild(this);

        internal override void OnAttached() => PhysicsBridge.AddCollider(this);

        internal override void OnDetached() => PhysicsBridge.RemoveCollider(this);

        internal override void OnActivationChanged() => PhysicsBridge.Rebuild(this);
    }
}
