using System;

namespace UnityEngine
{
    // Scripting Reference: Physics2D, the bounce threshold. velocityThreshold was renamed bounceThreshold in Unity 6
    // (6000.0.11f1 marks the old name obsolete as an error); 2022.3 has only velocityThreshold.
    // Twin: default 1 m/s as Unity's; fixtures built after a change use it as Box2D's restitution threshold.
    public partial class Physics2D
    {
        internal static float s_BounceThreshold = 1f;
#if UNITYAPI_6000
        public static float bounceThreshold { get => s_BounceThreshold; set => s_BounceThreshold = value; }
        [Obsolete("Physics2D.velocityThreshold is deprecated. Use Physics2D.bounceThreshold instead. (UnityUpgradable) -> bounceThreshold", true)]
        public static float velocityThreshold { get => s_BounceThreshold; set => s_BounceThreshold = value; }
#else
        public static float velocityThreshold { get => s_BounceThreshold; set => s_BounceThreshold = value; }
#endif
    }
}
