using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    // What scripts and views read from the rig.
    public sealed partial class LandingLegRig
    {
        /// <summary>
        /// The core foot settings the rig places with: the serialized fields in one place. Probes run from the predictor's
        /// ground layers through the body's physics scene.
        /// </summary>
        public LandingFootSettings FootSettings => new LandingFootSettings
        {
            StanceWidth = m_StanceWidth,
            ProbeHeight = m_ProbeHeight,
            ProbeDepth = m_ProbeDepth,
            ProbeAxis = m_ProbeAxis,
            LeadTime = m_LeadTime,
            CrouchPerSpeed = m_CrouchPerSpeed,
            MaxCrouchDepth = m_MaxCrouchDepth,
            RecoveryTime = m_RecoveryTime,
        };

        /// <summary>The core leg settings the rig poses with (Ankle Height, Air Extension, Max Hip Drop): see <see cref="LandingLegPose"/>.</summary>
        public LandingLegSettings LegSettings => new LandingLegSettings
        {
            AnkleHeight = m_AnkleHeight,
            AirExtension = m_AirExtension,
            MaxHipDrop = m_MaxHipDrop,
        };

        /// <summary>The predictor read every frame (found on this GameObject when none is assigned).</summary>
        public LandingPredictor Predictor => m_Predictor;

        /// <summary>The leg in front (takes the foot on the facing side).</summary>
        public LegChain FrontLeg => m_FrontLeg;

        /// <summary>The leg behind.</summary>
        public LegChain BackLeg => m_BackLeg;

        /// <summary>True when the character faces +X. Set it from a controller when <c>Face Velocity</c> is off.</summary>
        public bool FacingRight { get => m_FacingRight; set => m_FacingRight = value; }

        /// <summary>+1 facing +X, −1 facing −X.</summary>
        public float FacingSign => m_FacingRight ? 1f : -1f;

        /// <summary>What the legs are doing this frame.</summary>
        public LegPhase Phase => m_Phase;

        /// <summary>IK weight applied this frame, in [0, 1]: the blend from the air pose (0) to the planted feet (1).</summary>
        public float Weight => m_Weight;

        /// <summary>How far the crouch lowers the pelvis this frame (world units, ≥ 0); <see cref="HipDrop"/> comes on top.</summary>
        public float CrouchDepth => m_CrouchDepth;

        /// <summary>The last foot placement from the core (status None before the first landing).</summary>
        public LandingFeet LastFeet => m_LastFeet;

        /// <summary>Where the front ankle is sent this frame (world units), before the IK clamps it to the leg's reach.</summary>
        public Vector2 FrontTarget => m_Front.Pose.Target.ToUnity();

        /// <summary>Where the back ankle is sent this frame (world units).</summary>
        public Vector2 BackTarget => m_Back.Pose.Target.ToUnity();
    }
}
