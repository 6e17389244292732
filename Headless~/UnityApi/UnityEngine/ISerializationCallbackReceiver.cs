namespace UnityEngine
{
    // Scripting Reference: ISerializationCallbackReceiver. Unity calls OnBeforeSerialize just before it reads an object's fields to
    // serialize them, and OnAfterDeserialize once it has written the deserialized data into them (before Awake). In the twin, the
    // scene loader (UnityTwin.SceneLoader) calls OnAfterDeserialize on each MonoBehaviour it has filled; nothing serializes.
    public interface ISerializationCallbackReceiver
    {
        void OnBeforeSerialize();

        void OnAfterDeserialize();
    }
}
