using System;

namespace UnityEngine
{
    // Scripting Reference: Physics2D, the bounce threshold. velocityThreshold was renamed bounceThreshold in Unity 6
    // (6000.0.11f1 marks the old name obsolete as an error); 2022.3 has only velocityThreshold.
    public partial class Physics2D
    {
#if UNITYAPI_6000
        public static float bounceThreshold { get => throw null; set => throw null; }
        [Obsolete("Physics2D.velocityThreshold is deprecated. Use Physics2D.bounceThreshold instead. (UnityUpgradable) -> bounceThreshold", true)]
        public static float velocityThreshold { get => throw null; set => throw null; }
#else
        public static float velocityThreshold { get => throw null; set => throw null; }
#endif
    }
}
