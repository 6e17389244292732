using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// Drives two two-bone legs toward the landing a <see cref="LandingPredictor"/> predicts, so the feet meet the ground on time:
    /// <see cref="LandingFootPlacement"/> picks a target for each foot (probed onto the real ground), the IK weight rises along
    /// <see cref="LandingCurves.BlendWeight"/> over the lead time, a <see cref="CriticalSpring2D"/> keeps a flickering prediction from
    /// shaking the feet, and after touchdown the pelvis crouches by an amount that grows with the impact speed along the normal.
    /// While the feet are planted the pelvis also drops (up to <c>Max Hip Drop</c>) so the lower foot on a slope or step reaches.
    /// Standing, the feet stay planted under the body; with nothing to land on, the legs hang in their air pose.
    /// </summary>
    /// <remarks>
    /// Runs in <c>LateUpdate</c> at execution order <see cref="ExecutionOrder"/>: after the Animator, before 2D Animation's
    /// IKManager2D (order −2 in 2D Animation 9, −10 in newer versions), so LimbSolver2D targets set here are solved in the same frame. Nothing is allocated per frame.
    /// The built-in solver (<see cref="TwoBoneIk"/>) sets the bones' world Z rotations; bones need uniform positive scale.
    /// </remarks>
    [AddComponentMenu("Touchdown/Samples/Landing Leg Rig")]
    [DisallowMultipleComponent]
    [DefaultExecutionOrder(ExecutionOrder)]
    public sealed partial class LandingLegRig : MonoBehaviour
    {
        /// <summary>
        /// Script execution order of the rig (−30): strictly before every IKManager2D order (−2 in 2D Animation 9, −10 from
        /// later versions; an equal order would leave the two in undefined order), after default-order scripts' Update.
        /// </summary>
        public const int ExecutionOrder = -30;

        const float k_MaxLength = 10f;          // world units
        const float k_MaxHalfLife = 1f;         // seconds
        const float k_MinReleaseTime = 0.01f;   // seconds
        const float k_MaxReleaseTime = 2f;      // seconds

        [Header("Setup")]
        [SerializeField, Tooltip("The predictor whose landing the legs reach for. Empty: the one on this GameObject.")]
        LandingPredictor m_Predictor;

        [SerializeField, Tooltip("Lowered by the crouch after touchdown (along its parent's −Y); the hips should be below it. Optional.")]
        Transform m_Pelvis;

        [SerializeField, Tooltip("The leg in front: it takes the foot on the side the character faces.")]
        LegChain m_FrontLeg = new LegChain();

        [SerializeField, Tooltip("The leg behind: it takes the other foot.")]
        LegChain m_BackLeg = new LegChain();

        [SerializeField, Tooltip("Face the horizontal velocity (flips the knees). Off: set FacingRight from your controller.")]
        bool m_FaceVelocity = true;

        [Header("Feet")]
        [SerializeField, Tooltip("Distance between the feet along the landing surface (world units).")]
        [Range(0f, 2f)]
        float m_StanceWidth = 0.3f;

        [SerializeField, Tooltip("How far above the landing point each foot probe starts: the highest step a foot finds (world units).")]
        [Range(0f, 2f)]
        float m_ProbeHeight = 0.5f;

        [SerializeField, Tooltip("How far below the landing point each foot probe reaches: the deepest drop a foot finds (world units).")]
        [Range(0f, 2f)]
        float m_ProbeDepth = 0.6f;

        [SerializeField, Tooltip("Gravity: probe straight down (steps, ledges). Surface Normal: probe perpendicular to the landing surface.")]
        FootProbeAxis m_ProbeAxis = FootProbeAxis.Gravity;

        [SerializeField, Tooltip("Height of the ankle above the sole: the foot transform is placed this far above the ground (world units).")]
        [Range(0f, 1f)]
        float m_AnkleHeight = 0.08f;

        [SerializeField, Tooltip("Steepest landing surface the legs reach for (degrees from up). Steeper contacts (walls) keep the air pose.")]
        [Range(0f, 90f)]
        float m_MaxReachAngle = 60f;

        [Header("Timing")]
        [SerializeField, Tooltip("Seconds before touchdown the legs start reaching; the weight eases from 0 to 1 over this time.")]
        [Range(FootPlacementLimits.MinLeadTime, 1f)]
        float m_LeadTime = 0.25f;

        [SerializeField, Tooltip("Smoothing of the foot targets (seconds for half the distance to a new target). 0: no smoothing.")]
        [Range(0f, 0.3f)]
        float m_TargetHalfLife = 0.05f;

        [SerializeField, Tooltip("Seconds for the weight to fall back to 0 when the landing disappears or the body takes off.")]
        [Range(k_MinReleaseTime, 1f)]
        float m_ReleaseTime = 0.12f;

        [Header("Crouch")]
        [SerializeField, Tooltip("Crouch depth per m/s of impact speed into the surface (seconds).")]
        [Range(0f, 0.2f)]
        float m_CrouchPerSpeed = 0.035f;

        [SerializeField, Tooltip("Deepest crouch, whatever the impact (world units).")]
        [Range(0f, 1f)]
        float m_MaxCrouchDepth = 0.22f;

        [SerializeField, Tooltip("Seconds from touchdown until the crouch is over; it is deepest at a third of it.")]
        [Range(FootPlacementLimits.MinRecoveryTime, 2f)]
        float m_RecoveryTime = 0.35f;

        [SerializeField, Tooltip("Lower the pelvis up to this much while the feet are planted, so the lower foot on a slope or step reaches the ground (world units).")]
        [Range(0f, 0.5f)]
        float m_MaxHipDrop = 0.12f;

        [Header("Air pose")]
        [SerializeField, Tooltip("Air pose leg length as a fraction of the full leg, along the rest pose's hip-to-foot direction.")]
        [Range(0.3f, 1f)]
        float m_AirExtension = 0.8f;

        /// <summary>
        /// Sets up the rig from code (what the inspector fields do). The legs are measured again on the next frame, as they are
        /// posed then: call it with the legs in their rest pose (standing, facing +X), before the rig first runs. Never throws.
        /// </summary>
        /// <param name="predictor">The predictor to follow.</param>
        /// <param name="pelvis">Crouch transform, may be null.</param>
        /// <param name="frontLeg">The leg in front.</param>
        /// <param name="backLeg">The leg behind.</param>
        public void Configure(LandingPredictor predictor, Transform pelvis, LegChain frontLeg, LegChain backLeg)
        {
            if (m_Initialized)
                RestPelvis();
            m_Predictor = predictor;
            m_Pelvis = pelvis;
            m_FrontLeg = frontLeg ?? new LegChain();
            m_BackLeg = backLeg ?? new LegChain();
            m_Initialized = false;
        }

        /// <summary>Puts every setting back to its default (the inspector's Reset).</summary>
        public void RestoreDefaults()
        {
            m_FaceVelocity = true;
            m_StanceWidth = 0.3f;
            m_ProbeHeight = 0.5f;
            m_ProbeDepth = 0.6f;
            m_ProbeAxis = FootProbeAxis.Gravity;
            m_AnkleHeight = 0.08f;
            m_MaxReachAngle = 60f;
            m_LeadTime = 0.25f;
            m_TargetHalfLife = 0.05f;
            m_ReleaseTime = 0.12f;
            m_CrouchPerSpeed = 0.035f;
            m_MaxCrouchDepth = 0.22f;
            m_RecoveryTime = 0.35f;
            m_MaxHipDrop = 0.12f;
            m_AirExtension = 0.8f;
        }

        void Reset()
        {
            RestoreDefaults();
            TryGetComponent(out m_Predictor);
        }

        void OnValidate()
        {
            m_StanceWidth = Clamp(m_StanceWidth, 0f, FootPlacementLimits.MaxStanceWidth, 0.3f);
            m_ProbeHeight = Clamp(m_ProbeHeight, 0f, FootPlacementLimits.MaxProbeLength, 0.5f);
            m_ProbeDepth = Clamp(m_ProbeDepth, 0f, FootPlacementLimits.MaxProbeLength, 0.6f);
            m_AnkleHeight = Clamp(m_AnkleHeight, 0f, k_MaxLength, 0.08f);
            m_MaxReachAngle = Clamp(m_MaxReachAngle, 0f, 90f, 60f);
            m_LeadTime = Clamp(m_LeadTime, FootPlacementLimits.MinLeadTime, FootPlacementLimits.MaxLeadTime, 0.25f);
            m_TargetHalfLife = Clamp(m_TargetHalfLife, 0f, k_MaxHalfLife, 0.05f);
            m_ReleaseTime = Clamp(m_ReleaseTime, k_MinReleaseTime, k_MaxReleaseTime, 0.12f);
            m_CrouchPerSpeed = Clamp(m_CrouchPerSpeed, 0f, FootPlacementLimits.MaxCrouchPerSpeed, 0.035f);
            m_MaxCrouchDepth = Clamp(m_MaxCrouchDepth, 0f, FootPlacementLimits.MaxCrouchDepth, 0.22f);
            m_RecoveryTime = Clamp(m_RecoveryTime, FootPlacementLimits.MinRecoveryTime, FootPlacementLimits.MaxRecoveryTime, 0.35f);
            m_MaxHipDrop = Clamp(m_MaxHipDrop, 0f, k_MaxLength, 0.12f);
            m_AirExtension = Clamp(m_AirExtension, 0.3f, 1f, 0.8f);
            if (!Enum.IsDefined(typeof(FootProbeAxis), m_ProbeAxis))
                m_ProbeAxis = FootProbeAxis.Gravity;
        }

        // The rest pose is measured once (the legs are posed after that); disabling hands the pelvis back at rest.
        void OnDisable()
        {
            if (m_Initialized)
                RestPelvis();
            m_Weight = 0f;
            m_Phase = LegPhase.Airborne;
        }

        void LateUpdate()
        {
            if (!m_Initialized && !Initialize())
                return;
            float deltaTime = Time.deltaTime;
            UpdateFacing();
            Reach(deltaTime);
            UpdatePelvis();
            Compose();
            Solve(m_FrontLeg, ref m_Front);
            Solve(m_BackLeg, ref m_Back);
        }

        static float Clamp(float value, float min, float max, float fallback) =>
            float.IsNaN(value) ? fallback : value < min ? min : value > max ? max : value;
    }
}
