namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// How a two-bone leg is posed for a landing by <see cref="LandingLegPose"/>: how far the ankle sits above the sole, how far
    /// the leg hangs in the air pose and how far the pelvis may drop to reach a lower foot. Start from <see cref="Default"/>.
    /// Out-of-range values are not rejected: <see cref="LandingLegPose"/> clamps them into the ranges given here (NaN counts as 0).
    /// </summary>
    public struct LandingLegSettings
    {
        /// <summary>Height of the ankle above the sole, along the ground normal (world units, ≥ 0). Default 0.08.</summary>
        public float AnkleHeight;

        /// <summary>Air pose: the ankle hangs from the hip at this fraction of the full leg (upper + lower bone), in [0, 1]. Default 0.8.</summary>
        public float AirExtension;

        /// <summary>Deepest drop of the pelvis so the lower planted foot can be reached, on top of any crouch (world units, ≥ 0). Default 0.12.</summary>
        public float MaxHipDrop;

        /// <summary>Defaults for a human-sized character in a world measured in metres (the Landing Legs sample's rig).</summary>
        public static LandingLegSettings Default => new LandingLegSettings
        {
            AnkleHeight = 0.08f,
            AirExtension = 0.8f,
            MaxHipDrop = 0.12f,
        };
    }
}
