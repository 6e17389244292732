namespace UnityEngine
{
    // Scripting Reference: RaycastHit2D. fraction is relative to the distance passed to the query; the package uses distance instead.
    public partial struct RaycastHit2D
    {
        Vector2 m_Centroid;
        Vector2 m_Point;
        Vector2 m_Normal;
        float m_Distance;
        float m_Fraction;
        internal Collider2D m_Collider;

        public Vector2 centroid { get => m_Centroid; set => m_Centroid = value; }
        public Vector2 point { get => m_Point; set => m_Point = value; }
        public Vector2 normal { get => m_Normal; set => m_Normal = value; }
        public float distance { get => m_Distance; set => m_Distance = value; }
        public float fraction { get => m_Fraction; set => m_Fraction = value; }
        public Collider2D collider => m_Collider;
        public Rigidbody2D rigidbody => m_Collider != null ? m_Collider.attachedRigidbody : null;
        public Transform transform
        {
            get
            {
                Rigidbody2D body = rigidbody;
                return body != null ? body.transform : m_Collider != null ? m_Collider.transform : null;
            }
        }
        public static implicit operator bool(RaycastHit2D hit) => hit.m_Collider != null;
    }
}
