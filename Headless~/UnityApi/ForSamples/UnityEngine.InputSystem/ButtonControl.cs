namespace UnityEngine.InputSystem.Controls
{
    // Twin: reads UnityTwin.Keys (the same keys as the legacy Input twin).
    // Input System API reference: ButtonControl (its AxisControl/InputControl<float> bases are left out: unused).
    public partial class ButtonControl : InputControl
    {
        internal KeyCode m_Key;
        public bool isPressed => UnityTwin.Keys.IsHeld(m_Key);
        public bool wasPressedThisFrame => UnityTwin.Keys.WentDown(m_Key);
    }
}
