using System.Collections.Generic;
using UnityEngine;

namespace UnityTwin
{
    /// <summary>The twin's keyboard for the legacy Input Manager: tests hold keys; a key pressed this frame reads as "down" until the frame ends.</summary>
    public static class Keys
    {
        static readonly HashSet<KeyCode> s_Held = new HashSet<KeyCode>();
        static readonly HashSet<KeyCode> s_Down = new HashSet<KeyCode>();

        /// <summary>Presses (and holds) a key: Input.GetKeyDown is true for it during the next frame.</summary>
        public static void Press(KeyCode key)
        {
            if (s_Held.Add(key))
                s_Down.Add(key);
        }

        /// <summary>Releases a key.</summary>
        public static void Release(KeyCode key) => s_Held.Remove(key);

        internal static bool IsHeld(KeyCode key) => s_Held.Contains(key);

        internal static bool WentDown(KeyCode key) => s_Down.Contains(key);

        internal static void EndFrame() => s_Down.Clear();

        internal static void Reset()
        {
            s_Held.Clear();
            s_Down.Clear();
        }
    }
}
