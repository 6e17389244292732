namespace UnityEngine
{
    // Scripting Reference: Bounds (an axis-aligned box).
    public partial struct Bounds
    {
        Vector3 m_Center;
        Vector3 m_Extents;
        public Bounds(Vector3 center, Vector3 size) { m_Center = center; m_Extents = size * 0.5f; }
        public Vector3 center { get => m_Center; set => m_Center = value; }
        public Vector3 size { get => m_Extents * 2f; set => m_Extents = value * 0.5f; }
        public Vector3 extents { get => m_Extents; set => m_Extents = value; }
        public Vector3 min { get => m_Center - m_Extents; set => SetMinMax(value, max); }
        public Vector3 max { get => m_Center + m_Extents; set => SetMinMax(min, value); }
        public override bool Equals(object other) => other is Bounds b && m_Center.Equals(b.m_Center) && m_Extents.Equals(b.m_Extents);
        public override int GetHashCode() => m_Center.GetHashCode() ^ (m_Extents.GetHashCode() << 2);
        public override string ToString() => $"Center: {m_Center}, Extents: {m_Extents}";

        void SetMinMax(Vector3 min, Vector3 max)
        {
            m_Extents = (max - min) * 0.5f;
            m_Center = min + m_Extents;
        }
    }
}
