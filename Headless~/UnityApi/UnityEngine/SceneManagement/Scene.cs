namespace UnityEngine.SceneManagement
{
    // Scripting Reference: SceneManagement.Scene. Twin: one loaded scene (handle 1); default(Scene) is invalid.
    public partial struct Scene
    {
        internal int m_Handle;

        public bool IsValid() => m_Handle != 0;
    }
}
