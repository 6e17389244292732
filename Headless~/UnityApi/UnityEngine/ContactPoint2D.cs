namespace UnityEngine
{
    // Scripting Reference: ContactPoint2D. Twin: from Box2D's world manifold; collider is the incoming (other) collider and
    // otherCollider the one asked, normal points from collider toward otherCollider.
    public partial struct ContactPoint2D
    {
        internal Vector2 m_Point;
        internal Vector2 m_Normal;
        internal Collider2D m_Collider;
        internal Collider2D m_OtherCollider;
        internal float m_Separation;

        public Vector2 point => m_Point;
        public Vector2 normal => m_Normal;
        public Collider2D collider => m_Collider;
        public Collider2D otherCollider => m_OtherCollider;
    }
}
