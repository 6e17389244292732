namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>What <see cref="LandingFootSettings.Validate"/> found wrong; each names the field and its accepted range.</summary>
    public enum FootSettingsProblem
    {
        /// <summary>The settings are valid.</summary>
        None = 0,

        /// <summary><see cref="LandingFootSettings.StanceWidth"/> is NaN or outside [0, <see cref="FootPlacementLimits.MaxStanceWidth"/>].</summary>
        StanceWidth,

        /// <summary><see cref="LandingFootSettings.ProbeHeight"/> is NaN or outside [0, <see cref="FootPlacementLimits.MaxProbeLength"/>].</summary>
        ProbeHeight,

        /// <summary><see cref="LandingFootSettings.ProbeDepth"/> is NaN or outside [0, <see cref="FootPlacementLimits.MaxProbeLength"/>].</summary>
        ProbeDepth,

        /// <summary><see cref="LandingFootSettings.ProbeAxis"/> is not a defined <see cref="FootProbeAxis"/>.</summary>
        ProbeAxis,

        /// <summary><see cref="LandingFootSettings.LeadTime"/> is NaN or outside [<see cref="FootPlacementLimits.MinLeadTime"/>, <see cref="FootPlacementLimits.MaxLeadTime"/>].</summary>
        LeadTime,

        /// <summary><see cref="LandingFootSettings.CrouchPerSpeed"/> is NaN or outside [0, <see cref="FootPlacementLimits.MaxCrouchPerSpeed"/>].</summary>
        CrouchPerSpeed,

        /// <summary><see cref="LandingFootSettings.MaxCrouchDepth"/> is NaN or outside [0, <see cref="FootPlacementLimits.MaxCrouchDepth"/>].</summary>
        MaxCrouchDepth,

        /// <summary><see cref="LandingFootSettings.RecoveryTime"/> is NaN or outside [<see cref="FootPlacementLimits.MinRecoveryTime"/>, <see cref="FootPlacementLimits.MaxRecoveryTime"/>].</summary>
        RecoveryTime,
    }
}
