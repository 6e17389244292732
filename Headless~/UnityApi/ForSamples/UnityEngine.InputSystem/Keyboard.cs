using UnityEngine.InputSystem.Controls;

namespace UnityEngine.InputSystem
{
    // Input System API reference: Keyboard (the keys the sample reads). current is null when no keyboard is connected.
    public partial class Keyboard : InputDevice
    {
        static readonly Keyboard s_Current = new Keyboard();
        public static Keyboard current => s_Current;
        public KeyControl spaceKey { get; } = new KeyControl { m_Key = KeyCode.Space };
        public KeyControl aKey { get; } = new KeyControl { m_Key = KeyCode.A };
        public KeyControl dKey { get; } = new KeyControl { m_Key = KeyCode.D };
        public KeyControl jKey { get; } = new KeyControl { m_Key = KeyCode.J };
        public KeyControl wKey { get; } = new KeyControl { m_Key = KeyCode.W };
        public KeyControl upArrowKey { get; } = new KeyControl { m_Key = KeyCode.UpArrow };
        public KeyControl leftArrowKey { get; } = new KeyControl { m_Key = KeyCode.LeftArrow };
        public KeyControl rightArrowKey { get; } = new KeyControl { m_Key = KeyCode.RightArrow };
    }
}
