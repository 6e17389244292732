using System;

namespace UnityEngine
{
    // Scripting Reference: Physics2D, the bounce threshold. velocityThreshold was renamed bounceThreshold in Unity 6
    // (from 6000.0.0f1 the old name is obsolete as an error, per UnityCsReference); 2022.3 has only velocityThreshold.
    // Twin: the value (default 1 m/s) is Box2D 2.4.1's restitution threshold, given to every fixture before each step.
    public partial class Physics2D
    {
        internal static float s_BounceThreshold = 1f;

#if UNITYAPI_6000
        public static float bounceThreshold { get => s_BounceThreshold; set => s_BounceThreshold = ValidThreshold(value); }
        [Obsolete("Physics2D.velocityThreshold is deprecated. Use Physics2D.bounceThreshold instead. (UnityUpgradable) -> bounceThreshold", true)]
        public static float velocityThreshold { get => s_BounceThreshold; set => s_BounceThreshold = ValidThreshold(value); }
#else
        public static float velocityThreshold { get => s_BounceThreshold; set => s_BounceThreshold = ValidThreshold(value); }
#endif

        // A negative or non-finite threshold would make Box2D bounce every resting contact: keep the last valid value.
        static float ValidThreshold(float value) => value >= 0f && !float.IsInfinity(value) ? value : s_BounceThreshold;
    }
}
