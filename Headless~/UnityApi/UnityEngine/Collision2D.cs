namespace UnityEngine
{
    // Scripting Reference: Collision2D (what OnCollisionEnter2D/Stay2D/Exit2D receive). collider is the incoming collider,
    // otherCollider the receiver's own.
    public partial class Collision2D
    {
        internal Collider2D m_Collider;
        internal Collider2D m_OtherCollider;
        internal ContactPoint2D[] m_Contacts = new ContactPoint2D[0];
        internal Vector2 m_RelativeVelocity;

        public Collider2D collider => m_Collider;
        public Collider2D otherCollider => m_OtherCollider;
        public Rigidbody2D rigidbody => m_Collider != null ? m_Collider.attachedRigidbody : null;
        public Rigidbody2D otherRigidbody => m_OtherCollider != null ? m_OtherCollider.attachedRigidbody : null;
        public GameObject gameObject => m_Collider != null ? m_Collider.gameObject : null;
        public Vector2 relativeVelocity => m_RelativeVelocity;
        public int contactCount => m_Contacts.Length;
        public ContactPoint2D GetContact(int index) => m_Contacts[index];
    }
}
