namespace UnityEngine
{
    // Scripting Reference: Rigidbody2D, members only the sample uses (the type is declared in ../../UnityEngine/Rigidbody2D.cs).
    // Twin: stored only; the Transform always shows the pose of the last simulation step (one frame per fixed step, see UnityTwin.PlayerLoop).
    public sealed partial class Rigidbody2D
    {
        RigidbodyInterpolation2D m_Interpolation;

        public RigidbodyInterpolation2D interpolation { get => m_Interpolation; set => m_Interpolation = value; }
    }
}
