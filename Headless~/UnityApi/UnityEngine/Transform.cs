using System.Collections.Generic;

namespace UnityEngine
{
    // Scripting Reference: Transform. Twin: a local TRS per transform; world values are composed through the parents.
    // Moving a transform does not move the physics world until Physics2D.SyncTransforms or the next simulation step.
    public partial class Transform : Component
    {
        internal Transform m_Parent;
        internal readonly List<Transform> m_Children = new List<Transform>();
        internal Vector3 m_LocalPosition;
        internal Quaternion m_LocalRotation = Quaternion.identity;
        internal Vector3 m_LocalScale = new Vector3(1f, 1f, 1f);

        public Vector3 position
        {
            get => LocalToWorld.MultiplyPoint(Vector3.zero);
            set
            {
                m_LocalPosition = m_Parent == null ? value : m_Parent.LocalToWorld.AffineInverse.MultiplyPoint(value);
                Changed();
            }
        }
        public Vector3 eulerAngles { get => rotation.EulerAngles; set => rotation = Quaternion.Euler(value); }
        public Vector3 up { get => rotation.Rotate(Vector3.up); set => rotation = FromTo(Vector3.up, value); }
        public Vector3 localScale { get => m_LocalScale; set { m_LocalScale = value; Changed(); } }
        public Vector3 lossyScale => m_Parent == null ? m_LocalScale : Vector3.Scale(m_Parent.lossyScale, m_LocalScale);
        public Vector3 TransformPoint(Vector3 position) => LocalToWorld.MultiplyPoint(position);
        public Vector3 TransformVector(Vector3 vector) => LocalToWorld.MultiplyVector(vector);
        public bool IsChildOf(Transform parent)
        {
            for (Transform t = this; t != null; t = t.m_Parent)
            {
                if (ReferenceEquals(t, parent))
                    return true;
            }
            return false;
        }

        internal Matrix4x4 LocalToWorld
        {
            get
            {
                Matrix4x4 local = Matrix4x4.TRS(m_LocalPosition, m_LocalRotation, m_LocalScale);
                return m_Parent == null ? local : Matrix4x4.Mul(m_Parent.LocalToWorld, local);
            }
        }

        internal Transform parent => m_Parent;

        internal void SetParentInternal(Transform newParent)
        {
            m_Parent?.m_Children.Remove(this);
            m_Parent = newParent;
            newParent?.m_Children.Add(this);
        }

        internal void Changed() => UnityTwin.SceneGraph.TransformsChanged();

        static Quaternion FromTo(Vector3 from, Vector3 to)
        {
            Vector3 a = from.Normalized, b = to.Normalized;
            float cx = a.y * b.z - a.z * b.y, cy = a.z * b.x - a.x * b.z, cz = a.x * b.y - a.y * b.x;
            float dot = a.x * b.x + a.y * b.y + a.z * b.z;
            if (dot < -0.999999f)
                return new Quaternion(0f, 0f, 1f, 0f); // opposite: half a turn about z (the 2D axis)
            var q = new Quaternion(cx, cy, cz, 1f + dot);
            float n = (float)System.Math.Sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
            return new Quaternion(q.x / n, q.y / n, q.z / n, q.w / n);
        }
    }
}
