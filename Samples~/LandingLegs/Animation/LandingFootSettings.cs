using System;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// How the legs prepare for a landing: stance, ground probes, blend lead time and the crouch. The one source of these values:
    /// the sample's <c>LandingLegRig</c> serializes this struct (its inspector block, initialized and reset to <see cref="Default"/>)
    /// and the headless CLI poses its figure with <see cref="Default"/>. Start from <see cref="Default"/>, change what you need, and
    /// where the values are edited call <see cref="Clamped"/> (the component's <c>OnValidate</c>) or check them with
    /// <see cref="Validate"/>; <see cref="LandingFootPlacement.Place"/> with invalid settings returns <see cref="LandingFeetStatus.InvalidSettings"/>.
    /// </summary>
    [Serializable]
    public struct LandingFootSettings
    {
        /// <summary>Distance between the two feet along the surface tangent (world units, [0, <see cref="FootPlacementLimits.MaxStanceWidth"/>]). Default 0.3.</summary>
        public float StanceWidth;

        /// <summary>How far above the tangent line each foot probe starts, against the probe axis (world units, [0, <see cref="FootPlacementLimits.MaxProbeLength"/>]). The highest step a foot can find. Default 0.5.</summary>
        public float ProbeHeight;

        /// <summary>How far below the tangent line each foot probe ends, along the probe axis (world units, [0, <see cref="FootPlacementLimits.MaxProbeLength"/>]). The deepest drop a foot can find. Default 0.6.</summary>
        public float ProbeDepth;

        /// <summary>Which way the foot probes cast. Default <see cref="FootProbeAxis.Gravity"/>.</summary>
        public FootProbeAxis ProbeAxis;

        /// <summary>How long before touchdown the IK blend weight starts rising from 0 (seconds, [<see cref="FootPlacementLimits.MinLeadTime"/>, <see cref="FootPlacementLimits.MaxLeadTime"/>]). Default 0.25.</summary>
        public float LeadTime;

        /// <summary>Crouch depth per unit of impact speed along the normal (seconds, i.e. world units per world unit per second; [0, <see cref="FootPlacementLimits.MaxCrouchPerSpeed"/>]). Default 0.035.</summary>
        public float CrouchPerSpeed;

        /// <summary>Deepest crouch, whatever the impact (world units, [0, <see cref="FootPlacementLimits.MaxCrouchDepth"/>]). Default 0.22.</summary>
        public float MaxCrouchDepth;

        /// <summary>Seconds from touchdown until the crouch is over; it is deepest at a third of it ([<see cref="FootPlacementLimits.MinRecoveryTime"/>, <see cref="FootPlacementLimits.MaxRecoveryTime"/>]). Default 0.35.</summary>
        public float RecoveryTime;

        /// <summary>
        /// Defaults for a human-sized character in a world measured in metres, tuned on the sample's 1.6 m character with
        /// 0.44 + 0.44 m legs: a 0.3 m stance (about a third of the leg), probes that find a 0.5 m step up and a 0.6 m drop (the
        /// sample level's steps), a 0.25 s reach, and a crouch of 0.035 m per m/s of impact capped at 0.22 m, over by 0.35 s.
        /// </summary>
        public static LandingFootSettings Default => new LandingFootSettings
        {
            StanceWidth = 0.3f,
            ProbeHeight = 0.5f,
            ProbeDepth = 0.6f,
            ProbeAxis = FootProbeAxis.Gravity,
            LeadTime = 0.25f,
            CrouchPerSpeed = 0.035f,
            MaxCrouchDepth = 0.22f,
            RecoveryTime = 0.35f,
        };

        /// <summary>
        /// A copy with every field brought into its range (<see cref="FootPlacementLimits"/>): a value beyond a limit becomes the
        /// limit, a NaN or an undefined <see cref="ProbeAxis"/> takes the <see cref="Default"/> value. The result always passes
        /// <see cref="Validate"/>. Never throws.
        /// </summary>
        /// <returns>The clamped settings.</returns>
        public LandingFootSettings Clamped()
        {
            LandingFootSettings d = Default;
            return new LandingFootSettings
            {
                StanceWidth = Clamp(StanceWidth, 0f, FootPlacementLimits.MaxStanceWidth, d.StanceWidth),
                ProbeHeight = Clamp(ProbeHeight, 0f, FootPlacementLimits.MaxProbeLength, d.ProbeHeight),
                ProbeDepth = Clamp(ProbeDepth, 0f, FootPlacementLimits.MaxProbeLength, d.ProbeDepth),
                ProbeAxis = ProbeAxis == FootProbeAxis.Gravity || ProbeAxis == FootProbeAxis.SurfaceNormal ? ProbeAxis : d.ProbeAxis,
                LeadTime = Clamp(LeadTime, FootPlacementLimits.MinLeadTime, FootPlacementLimits.MaxLeadTime, d.LeadTime),
                CrouchPerSpeed = Clamp(CrouchPerSpeed, 0f, FootPlacementLimits.MaxCrouchPerSpeed, d.CrouchPerSpeed),
                MaxCrouchDepth = Clamp(MaxCrouchDepth, 0f, FootPlacementLimits.MaxCrouchDepth, d.MaxCrouchDepth),
                RecoveryTime = Clamp(RecoveryTime, FootPlacementLimits.MinRecoveryTime, FootPlacementLimits.MaxRecoveryTime, d.RecoveryTime),
            };
        }

        /// <summary>Checks every field against <see cref="FootPlacementLimits"/>.</summary>
        /// <returns>The first problem found, or <see cref="FootSettingsProblem.None"/>.</returns>
        public FootSettingsProblem Validate()
        {
            if (!InRange(StanceWidth, 0f, FootPlacementLimits.MaxStanceWidth))
                return FootSettingsProblem.StanceWidth;
            if (!InRange(ProbeHeight, 0f, FootPlacementLimits.MaxProbeLength))
                return FootSettingsProblem.ProbeHeight;
            if (!InRange(ProbeDepth, 0f, FootPlacementLimits.MaxProbeLength))
                return FootSettingsProblem.ProbeDepth;
            if (ProbeAxis != FootProbeAxis.Gravity && ProbeAxis != FootProbeAxis.SurfaceNormal)
                return FootSettingsProblem.ProbeAxis;
            if (!InRange(LeadTime, FootPlacementLimits.MinLeadTime, FootPlacementLimits.MaxLeadTime))
                return FootSettingsProblem.LeadTime;
            if (!InRange(CrouchPerSpeed, 0f, FootPlacementLimits.MaxCrouchPerSpeed))
                return FootSettingsProblem.CrouchPerSpeed;
            if (!InRange(MaxCrouchDepth, 0f, FootPlacementLimits.MaxCrouchDepth))
                return FootSettingsProblem.MaxCrouchDepth;
            if (!InRange(RecoveryTime, FootPlacementLimits.MinRecoveryTime, FootPlacementLimits.MaxRecoveryTime))
                return FootSettingsProblem.RecoveryTime;
            return FootSettingsProblem.None;
        }

        /// <summary>IK blend weight in [0, 1] for <paramref name="timeToLand"/>: <see cref="LandingCurves.BlendWeight"/> with <see cref="LeadTime"/>.</summary>
        /// <param name="timeToLand">Seconds until touchdown (≤ 0 once touching).</param>
        /// <returns>0 before the lead window, 1 from touchdown on, a smoothstep in between; 0 for NaN.</returns>
        public float BlendWeight(float timeToLand) => LandingCurves.BlendWeight(timeToLand, LeadTime);

        /// <summary>Deepest crouch for an impact (world units): <see cref="LandingCurves.CrouchPeakDepth"/> with <see cref="CrouchPerSpeed"/> and <see cref="MaxCrouchDepth"/>.</summary>
        /// <param name="normalImpactSpeed">Approach speed along the normal (world units per second), see <see cref="LandingCurves.NormalImpactSpeed"/>.</param>
        /// <returns>The peak depth, in [0, <see cref="MaxCrouchDepth"/>]; 0 for NaN or negative input.</returns>
        public float CrouchPeakDepth(float normalImpactSpeed) =>
            LandingCurves.CrouchPeakDepth(normalImpactSpeed, CrouchPerSpeed, MaxCrouchDepth);

        /// <summary>Crouch depth (world units) at <paramref name="timeSinceContact"/>: <see cref="LandingCurves.CrouchDepth"/> of <see cref="CrouchPeakDepth"/> over <see cref="RecoveryTime"/>.</summary>
        /// <param name="timeSinceContact">Seconds since touchdown.</param>
        /// <param name="normalImpactSpeed">Approach speed along the normal at touchdown (world units per second).</param>
        /// <returns>The depth, ≥ 0; 0 before contact, after <see cref="RecoveryTime"/> and for NaN input.</returns>
        public float CrouchDepth(float timeSinceContact, float normalImpactSpeed) =>
            LandingCurves.CrouchDepth(timeSinceContact, CrouchPeakDepth(normalImpactSpeed), RecoveryTime);

        static bool InRange(float value, float min, float max) => value >= min && value <= max; // false for NaN

        internal static float Clamp(float value, float min, float max, float fallback) =>
            float.IsNaN(value) ? fallback : value < min ? min : value > max ? max : value;
    }
}
