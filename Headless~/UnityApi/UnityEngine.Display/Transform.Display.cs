namespace UnityEngine
{
    // Scripting Reference: Transform rotation and space conversion (the rest is in UnityEngine/Transform.cs).
    public partial class Transform
    {
        public Quaternion rotation
        {
            get => m_Parent == null ? m_LocalRotation : Quaternion.Mul(m_Parent.rotation, m_LocalRotation);
            set
            {
                m_LocalRotation = m_Parent == null ? value : Quaternion.Mul(m_Parent.rotation.Inverse, value);
                Changed();
            }
        }
        public void SetPositionAndRotation(Vector3 position, Quaternion rotation)
        {
            this.rotation = rotation;
            this.position = position;
        }
        public Vector3 InverseTransformPoint(Vector3 position) => LocalToWorld.AffineInverse.MultiplyPoint(position);
        public Vector3 InverseTransformPoint(float x, float y, float z) => InverseTransformPoint(new Vector3(x, y, z));
    }
}
