namespace UnityEngine
{
    // Scripting Reference: Transform, members only the sample uses (the type is declared in ../../UnityEngine/Transform.cs).
    public partial class Transform
    {
        public Vector3 localPosition { get => m_LocalPosition; set { m_LocalPosition = value; Changed(); } }
        public void SetParent(Transform parent, bool worldPositionStays)
        {
            Vector3 worldPosition = position;
            Quaternion worldRotation = rotation;
            UnityTwin.Messages.ChangeActivation(gameObject, () => SetParentInternal(parent));
            if (worldPositionStays)
                SetPositionAndRotation(worldPosition, worldRotation);
            UnityTwin.SceneGraph.ParentChanged(this);
            Changed();
        }
    }
}
