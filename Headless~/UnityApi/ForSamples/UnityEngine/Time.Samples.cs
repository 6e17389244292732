namespace UnityEngine
{
    // Scripting Reference: Time, members only the sample uses (the type is declared in ../../UnityEngine/Time.cs).
    // Inside FixedUpdate Unity returns the fixed values (deltaTime = fixedDeltaTime, time = fixedTime).
    public partial class Time
    {
        public static float deltaTime => s_InFixedTimeStep ? s_FixedDeltaTime : s_DeltaTime;
        public static float time => (float)timeAsDouble;
    }
}
