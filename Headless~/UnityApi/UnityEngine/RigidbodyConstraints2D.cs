using System;

namespace UnityEngine
{
    // Scripting Reference: RigidbodyConstraints2D (flags; every version 2022.3-6000.x).
    [Flags]
    public enum RigidbodyConstraints2D
    {
        None = 0,
        FreezePositionX = 1,
        FreezePositionY = 2,
        FreezePosition = 3,
        FreezeRotation = 4,
        FreezeAll = 7,
    }
}
