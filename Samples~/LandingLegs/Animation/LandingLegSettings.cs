using System;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// How a two-bone leg is posed and driven for a landing: how far the ankle sits above the sole, how far the leg hangs in the air
    /// pose, how far the pelvis may drop to reach a lower foot, the steepest surface the feet reach for, and how the rig smooths
    /// its targets and lets go. The one source of these values: the sample's <c>LandingLegRig</c> serializes this struct (initialized
    /// and reset to <see cref="Default"/>) and the headless CLI poses its figure with <see cref="Default"/>. <see cref="LandingLegPose"/>
    /// clamps what it reads (NaN counts as 0); <see cref="Clamped"/> brings every field into the ranges given here.
    /// </summary>
    [Serializable]
    public struct LandingLegSettings
    {
        /// <summary>Largest <see cref="AnkleHeight"/> and <see cref="MaxHipDrop"/> accepted by <see cref="Clamped"/> (world units).</summary>
        public const float MaxLength = 10f;

        /// <summary>Smallest <see cref="AirExtension"/> accepted by <see cref="Clamped"/> (a fraction of the leg).</summary>
        public const float MinAirExtension = 0.3f;

        /// <summary>Largest <see cref="TargetHalfLife"/> accepted by <see cref="Clamped"/> (seconds).</summary>
        public const float MaxHalfLife = 1f;

        /// <summary>Shortest <see cref="ReleaseTime"/> accepted by <see cref="Clamped"/> (seconds).</summary>
        public const float MinReleaseTime = 0.01f;

        /// <summary>Longest <see cref="ReleaseTime"/> accepted by <see cref="Clamped"/> (seconds).</summary>
        public const float MaxReleaseTime = 2f;

        /// <summary>Height of the ankle above the sole, along the ground normal (world units, [0, <see cref="MaxLength"/>]). Default 0.08.</summary>
        public float AnkleHeight;

        /// <summary>Air pose: the ankle hangs from the hip at this fraction of the full leg (upper + lower bone), in [<see cref="MinAirExtension"/>, 1]. Default 0.8.</summary>
        public float AirExtension;

        /// <summary>Deepest drop of the pelvis so the lower planted foot can be reached, on top of any crouch (world units, [0, <see cref="MaxLength"/>]). Default 0.12.</summary>
        public float MaxHipDrop;

        /// <summary>Steepest landing surface the feet reach for (degrees from up, [0, 90]); steeper contacts (walls) keep the air pose. Default 60.</summary>
        public float MaxReachAngle;

        /// <summary>Smoothing of the planted foot targets: seconds for half the distance to a new target ([0, <see cref="MaxHalfLife"/>], 0 = none). Default 0.05.</summary>
        public float TargetHalfLife;

        /// <summary>Seconds for the IK weight to fall back to 0 when the landing disappears or the body takes off ([<see cref="MinReleaseTime"/>, <see cref="MaxReleaseTime"/>]). Default 0.12.</summary>
        public float ReleaseTime;

        /// <summary>
        /// Defaults for a human-sized character in a world measured in metres (the sample's 1.6 m character): an 8 cm ankle, the air
        /// pose at 80 % of the leg, up to 12 cm of hip drop, reaching for surfaces up to 60° (steeper is a wall), 50 ms target
        /// smoothing and a 120 ms release.
        /// </summary>
        public static LandingLegSettings Default => new LandingLegSettings
        {
            AnkleHeight = 0.08f,
            AirExtension = 0.8f,
            MaxHipDrop = 0.12f,
            MaxReachAngle = 60f,
            TargetHalfLife = 0.05f,
            ReleaseTime = 0.12f,
        };

        /// <summary>
        /// A copy with every field brought into its range: a value beyond a limit becomes the limit, a NaN takes the
        /// <see cref="Default"/> value. Never throws.
        /// </summary>
        /// <returns>The clamped settings.</returns>
        public LandingLegSettings Clamped()
        {
            LandingLegSettings d = Default;
            return new LandingLegSettings
            {
                AnkleHeight = LandingFootSettings.Clamp(AnkleHeight, 0f, MaxLength, d.AnkleHeight),
                AirExtension = LandingFootSettings.Clamp(AirExtension, MinAirExtension, 1f, d.AirExtension),
                MaxHipDrop = LandingFootSettings.Clamp(MaxHipDrop, 0f, MaxLength, d.MaxHipDrop),
                MaxReachAngle = LandingFootSettings.Clamp(MaxReachAngle, 0f, 90f, d.MaxReachAngle),
                TargetHalfLife = LandingFootSettings.Clamp(TargetHalfLife, 0f, MaxHalfLife, d.TargetHalfLife),
                ReleaseTime = LandingFootSettings.Clamp(ReleaseTime, MinReleaseTime, MaxReleaseTime, d.ReleaseTime),
            };
        }
    }
}
