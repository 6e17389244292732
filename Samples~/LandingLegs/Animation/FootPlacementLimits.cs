namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// Every limit of <see cref="LandingFootSettings"/>, in one place: <see cref="LandingFootSettings.Validate"/> and the
    /// Unity inspector's <c>[Min]</c>/<c>[Range]</c> attributes both use these.
    /// </summary>
    public static class FootPlacementLimits
    {
        /// <summary>Largest coordinate magnitude accepted for a contact, a foot or an IK point (world units), as the core's predictions.</summary>
        public const float MaxCoordinate = 1e7f;

        /// <summary>Widest stance accepted (world units between the feet).</summary>
        public const float MaxStanceWidth = 100f;

        /// <summary>Longest probe part accepted, above or below the tangent line (world units).</summary>
        public const float MaxProbeLength = 100f;

        /// <summary>Shortest blend lead time accepted (seconds).</summary>
        public const float MinLeadTime = 1e-3f;

        /// <summary>Longest blend lead time accepted (seconds).</summary>
        public const float MaxLeadTime = 10f;

        /// <summary>Largest crouch depth per unit of normal impact speed accepted (seconds: world units per world unit per second).</summary>
        public const float MaxCrouchPerSpeed = 10f;

        /// <summary>Largest crouch depth accepted (world units).</summary>
        public const float MaxCrouchDepth = 100f;

        /// <summary>Shortest crouch recovery time accepted (seconds).</summary>
        public const float MinRecoveryTime = 1e-3f;

        /// <summary>Longest crouch recovery time accepted (seconds).</summary>
        public const float MaxRecoveryTime = 10f;
    }
}
