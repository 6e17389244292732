namespace UnityEngine
{
    // Scripting Reference: Time. Twin: UnityTwin.PlayerLoop advances the clocks; Physics2D.Simulate advances none of them.
    public partial class Time
    {
        internal static float s_FixedDeltaTime = 0.02f;
        internal static double s_FixedTime;
        internal static double s_Time;
        internal static float s_DeltaTime;
        internal static bool s_InFixedTimeStep;

        public static float fixedDeltaTime
        {
            get => s_FixedDeltaTime;
            set => s_FixedDeltaTime = value < 0.0001f ? 0.0001f : value; // Unity clamps the fixed step to at least 0.0001 s
        }
        public static double fixedTimeAsDouble => s_FixedTime;
        public static double timeAsDouble => s_InFixedTimeStep ? s_FixedTime : s_Time;
        public static bool inFixedTimeStep => s_InFixedTimeStep;
    }
}
