using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// Drives two two-bone legs toward the landing a <see cref="LandingPredictor"/> predicts, so the feet meet the ground on time:
    /// <see cref="LandingFootPlacement"/> picks a target for each foot (probed onto the real ground), the IK weight rises along
    /// <see cref="LandingCurves.BlendWeight"/> over the lead time, a <see cref="CriticalSpring2D"/> keeps a flickering prediction from
    /// shaking the feet, and after touchdown the pelvis crouches by an amount that grows with the impact speed along the normal.
    /// While the feet are planted the pelvis also drops (up to <see cref="LandingLegSettings.MaxHipDrop"/>) so the lower foot on a
    /// slope or step reaches. Standing, the feet stay planted under the body; with nothing to land on, the legs hang in their air pose.
    /// </summary>
    /// <remarks>
    /// This file is the component: its serialized setup and settings and what scripts read back. <c>LandingLegRig.Reach.cs</c> is
    /// the per-frame work (contact, feet, weight, crouch, pelvis); <see cref="LegState"/> measures, poses and turns one leg.
    /// Runs in <c>LateUpdate</c> at execution order <see cref="ExecutionOrder"/>: after the Animator, before 2D Animation's
    /// IKManager2D (order −2 in 2D Animation 9, −10 in newer versions), so LimbSolver2D targets set here are solved in the same
    /// frame. Nothing is allocated per frame. The built-in solver (<see cref="TwoBoneIk"/>) sets the bones' world Z rotations;
    /// bones need uniform positive scale.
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

        [Header("Settings")]
        [SerializeField, Tooltip("Stance, foot probes, lead time and crouch (world units and seconds), as LandingFootPlacement uses them.")]
        LandingFootSettings m_Feet = LandingFootSettings.Default;

        [SerializeField, Tooltip("Ankle height, air pose, hip drop, steepest reachable surface, target smoothing and release time.")]
        LandingLegSettings m_Legs = LandingLegSettings.Default;

#if TOUCHDOWN_2D_ANIMATION
        [Header("2D Animation")]
        [SerializeField, Tooltip("Solve the legs' LimbSolver2D here, right after moving their targets. Off: an IKManager2D above them solves (order -2).")]
        bool m_UpdateLimbSolvers;

        /// <summary>True to run each leg's LimbSolver2D from the rig instead of leaving it to an IKManager2D.</summary>
        public bool UpdateLimbSolvers { get => m_UpdateLimbSolvers; set => m_UpdateLimbSolvers = value; }
#endif

        /// <summary>Stance, probes, lead time and crouch the rig places the feet with; assigning clamps each field into its range.</summary>
        public LandingFootSettings FootSettings { get => m_Feet; set => m_Feet = value.Clamped(); }

        /// <summary>Ankle height, air pose, hip drop, reach angle, smoothing and release (see <see cref="LandingLegSettings"/>); assigning clamps.</summary>
        public LandingLegSettings LegSettings { get => m_Legs; set => m_Legs = value.Clamped(); }

        /// <summary>The predictor read every frame (found on this GameObject when none is assigned).</summary>
        public LandingPredictor Predictor => m_Predictor;

        /// <summary>The crouch transform (lowered after touchdown), or null.</summary>
        public Transform Pelvis => m_Pelvis;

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

        /// <summary>How far the pelvis is lowered this frame so that the lower planted foot can be reached (world units, ≥ 0).</summary>
        public float HipDrop => m_HipDrop;

        /// <summary>The last foot placement (status None before the first landing).</summary>
        public LandingFeet LastFeet => m_LastFeet;

        /// <summary>Where the front ankle is sent this frame (world units), before the IK clamps it to the leg's reach.</summary>
        public Vector2 FrontTarget => m_Front.Pose.Target.ToUnity();

        /// <summary>Where the back ankle is sent this frame (world units).</summary>
        public Vector2 BackTarget => m_Back.Pose.Target.ToUnity();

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

        /// <summary>Puts every setting back to its default (the inspector's Reset): <see cref="LandingFootSettings.Default"/> and <see cref="LandingLegSettings.Default"/>.</summary>
        public void RestoreDefaults()
        {
            m_FaceVelocity = true;
            m_Feet = LandingFootSettings.Default;
            m_Legs = LandingLegSettings.Default;
        }

        void Reset()
        {
            RestoreDefaults();
            TryGetComponent(out m_Predictor);
        }

        void OnValidate()
        {
            m_Feet = m_Feet.Clamped();
            m_Legs = m_Legs.Clamped();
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
#if TOUCHDOWN_2D_ANIMATION
            m_Front.Apply(m_FrontLeg, BendOf(m_FrontLeg), m_UpdateLimbSolvers);
            m_Back.Apply(m_BackLeg, BendOf(m_BackLeg), m_UpdateLimbSolvers);
#else
            m_Front.Apply(m_FrontLeg);
            m_Back.Apply(m_BackLeg);
#endif
        }
    }
}
