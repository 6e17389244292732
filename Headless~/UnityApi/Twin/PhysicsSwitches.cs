namespace UnityTwin
{
    /// <summary>
    /// Behaviours of the twin where Unity's Scripting Reference is silent, as switches so tests can run both ways.
    /// <see cref="PlayerLoop.ResetWorld"/> puts them back to their defaults.
    /// </summary>
    public static class PhysicsSwitches
    {
        /// <summary>
        /// True (default): <c>Physics2D.queriesStartInColliders = false</c> also hides colliders a Circle/Box/CapsuleCast starts
        /// in, as it does for rays. False: shape casts report such colliders (distance 0) whatever the setting.
        /// </summary>
        public static bool ShapeCastsHonourStartInColliders { get; set; } = true;

        internal static void Reset() => ShapeCastsHonourStartInColliders = true;
    }
}
