using System;
using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// Predicts where and when this body, in flight, will first touch a surface, so animation can prepare (legs reaching for the
    /// ground before touchdown). A thin shell over <see cref="LandingSolver"/>: it reads the Rigidbody2D and the physics settings at
    /// prediction time, sweeps the chosen <see cref="CastShape"/> through the body's physics scene, and caches the result.
    /// Works with a dynamic or kinematic Rigidbody2D on the same GameObject, or without one when the caller supplies the launch
    /// (<see cref="TryPredictLanding(Vector2, Vector2, out LandingPrediction)"/>). Predictions allocate nothing and never throw.
    /// </summary>
    [AddComponentMenu("Touchdown/Landing Predictor")]
    [DisallowMultipleComponent]
    [HelpURL(DocumentationLinks.LandingPredictor)]
    [DefaultExecutionOrder(ExecutionOrder)]
    public sealed partial class LandingPredictor : MonoBehaviour
    {
        /// <summary>
        /// Script execution order of the component (100): its FixedUpdate prediction runs after controllers at the default
        /// order 0 have set this step's velocity (a jump), and before the physics step. Override it in Project Settings if needed.
        /// </summary>
        public const int ExecutionOrder = 100;

        /// <summary>Colliders of the body that <see cref="CastShape.AttachedColliders"/> can cast; more make the probe unsupported.</summary>
        public const int MaxAttachedColliders = 8;

        /// <summary>Extra seconds past <see cref="ImminentLeadTime"/> a prediction must reach to re-arm <see cref="LandingImminent"/> in mid-air.</summary>
        public const float ImminentRearmMargin = 0.1f;

        /// <summary>Most bounces past the first contact that the gizmo (<see cref="PreviewBounces"/>) and <see cref="LandingArcRenderer.Bounces"/> draw.</summary>
        public const int MaxDrawnBounces = 64;

        [Header("Motion")]
        [SerializeField, Tooltip("Fixed Step replays Unity's physics step by step (follows a Rigidbody2D to float rounding). Analytic samples the closed-form parabola and refines the hit; Paper is the unrefined original method.")]
        MotionModel m_MotionModel = MotionModel.FixedStep;

        [SerializeField, Tooltip("Sampling step of the Analytic and Paper models (seconds). Fixed Step always uses Time.fixedDeltaTime.")]
        [Range(PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep)]
        float m_TimeStep = PredictionSettings.Default.TimeStep;

        [SerializeField, Tooltip("Most steps searched per prediction. The search also stops at Max Time.")]
        [Min(PredictionLimits.MinSteps)]
        int m_MaxSteps = PredictionSettings.Default.MaxSteps;

        [SerializeField, Tooltip("Longest flight searched (seconds). Nothing farther ahead is reported.")]
        [Min(PredictionLimits.MinTimeStep)]
        float m_MaxTime = PredictionSettings.Default.MaxTime;

        [SerializeField, Tooltip("Largest fall speed along gravity your controller allows (world units per second). 0 = none, like a plain Rigidbody2D.")]
        [Min(0f)]
        float m_TerminalSpeed;

        [SerializeField, Tooltip("Gravity multiplier your controller applies while the body rises. 1 = plain Rigidbody2D.")]
        [Range(0f, PredictionLimits.MaxGravityMultiplier)]
        float m_RiseGravityMultiplier = PredictionSettings.Default.RiseGravityMultiplier;

        [SerializeField, Tooltip("Gravity multiplier your controller applies while the body falls. 1 = plain Rigidbody2D.")]
        [Range(0f, PredictionLimits.MaxGravityMultiplier)]
        float m_FallGravityMultiplier = PredictionSettings.Default.FallGravityMultiplier;

        [Header("Casting")]
        [SerializeField, Tooltip("Layers the body can land on.")]
        LayerMask m_GroundLayers = Physics2D.DefaultRaycastLayers;

        [SerializeField, Tooltip("What is swept along the path: a ray from the probe offset (a foot), a circle, capsule or box, or the body's own attached colliders (matches physics contacts).")]
        CastShape m_CastShape = CastShape.AttachedColliders;

        [SerializeField, Tooltip("Ray origin or shape centre relative to the body's position, in world units, rotated with the body. Not used by Attached Colliders.")]
        Vector2 m_ProbeOffset;

        [SerializeField, Tooltip("Circle radius (world units).")]
        [Min(0f)]
        float m_ProbeRadius = 0.5f;

        [SerializeField, Tooltip("Capsule or box size: total width and height (world units).")]
        Vector2 m_ProbeSize = new Vector2(1f, 2f);

        [SerializeField, Tooltip("Capsule axis.")]
        CapsuleDirection2D m_CapsuleDirection = CapsuleDirection2D.Vertical;

        [SerializeField, Tooltip("Steepest surface counted as ground (degrees from up). Steeper is a wall, facing down a ceiling.")]
        [Range(0f, PredictionLimits.MaxGroundAngle)]
        float m_MaxGroundAngle = PredictionSettings.Default.MaxGroundAngle;

        [SerializeField, Tooltip("Also land on trigger colliders. Off: triggers are ignored.")]
        bool m_IncludeTriggers;

        [SerializeField, Tooltip("Treat PlatformEffector2D one-way platforms like physics does: passed from below, landed on from above.")]
        bool m_OneWayPlatforms = true;

        [Header("Updates and events")]
        [SerializeField, Tooltip("Every Fixed Update: refresh the prediction from the body before each physics step. Manual: only when a script asks.")]
        PredictionUpdateMode m_UpdateMode = PredictionUpdateMode.EveryFixedUpdate;

        [SerializeField, Tooltip("LandingImminent fires once per flight when the time to land drops to this (seconds).")]
        [Min(0f)]
        float m_ImminentLeadTime = 0.15f;

        // Serialized in every build so the serialization layout is the same in the Editor and in players
        // (an #if UNITY_EDITOR field breaks asset loading without type trees); only the Editor gizmo reads it.
        [SerializeField, Tooltip("Editor preview only: launch velocity (world units per second) the gizmo previews in Edit Mode, when the body is not moving. Never used at runtime.")]
        Vector2 m_PreviewLaunchVelocity = new Vector2(4f, 6f);

        [SerializeField, Tooltip("Editor gizmo only: bounces the Scene-view arc follows past the first contact, with the body's and the surfaces' Physics Material 2D, each contact marked with its normal. 0 = first contact only. Never used at runtime.")]
        [Range(0, MaxDrawnBounces)]
        int m_PreviewBounces;

        // Editor preview of a jump plan (serialized in every build for the same layout reason; only the Editor gizmo reads them).
        [Header("Jump preview (Editor only)")]
        [SerializeField, Tooltip("Editor preview only: while selected, the gizmo plans a jump to Preview Jump Target and draws it (the target handle is draggable in Edit Mode). Never used at runtime.")]
        bool m_PreviewJump;

        [SerializeField, Tooltip("Editor preview only: the point the planned jump should touch, relative to the body's position (world units).")]
        Vector2 m_PreviewJumpTarget = k_DefaultPreviewJumpTarget;

        [SerializeField, Tooltip("Editor preview only: what the previewed plan holds fixed. None plans the smallest launch speed.")]
        JumpConstraint.Quantity m_PreviewJumpFixed;

        [SerializeField, Tooltip("Editor preview only: the fixed launch speed (world units per second), flight time (seconds) or apex height (world units).")]
        [Min(0f)]
        float m_PreviewJumpValue = k_DefaultPreviewJumpValue;

        [SerializeField, Tooltip("Editor preview only: with a fixed speed, plan the high arc.")]
        bool m_PreviewJumpHighArc;

        void Reset() => RestoreDefaults();

        void OnValidate() => ClampSerializedValues();

        void FixedUpdate()
        {
            if (m_UpdateMode == PredictionUpdateMode.EveryFixedUpdate)
                TryPredictLanding(out _);
        }

        /// <summary>Puts every serialized setting back to its default (what <c>Reset</c> in the inspector does).</summary>
        public void RestoreDefaults()
        {
            PredictionSettings defaults = PredictionSettings.Default;
            m_MotionModel = defaults.Model;
            m_TimeStep = defaults.TimeStep;
            m_MaxSteps = defaults.MaxSteps;
            m_MaxTime = defaults.MaxTime;
            m_TerminalSpeed = 0f;
            m_RiseGravityMultiplier = defaults.RiseGravityMultiplier;
            m_FallGravityMultiplier = defaults.FallGravityMultiplier;
            m_GroundLayers = Physics2D.DefaultRaycastLayers;
            m_CastShape = CastShape.AttachedColliders;
            m_ProbeOffset = Vector2.zero;
            m_ProbeRadius = 0.5f;
            m_ProbeSize = new Vector2(1f, 2f);
            m_CapsuleDirection = CapsuleDirection2D.Vertical;
            m_MaxGroundAngle = defaults.MaxGroundAngle;
            m_IncludeTriggers = false;
            m_OneWayPlatforms = true;
            m_UpdateMode = PredictionUpdateMode.EveryFixedUpdate;
            m_ImminentLeadTime = 0.15f;
            m_PreviewLaunchVelocity = new Vector2(4f, 6f);
            m_PreviewBounces = 0;
            m_PreviewJump = false;
            m_PreviewJumpTarget = k_DefaultPreviewJumpTarget;
            m_PreviewJumpFixed = JumpConstraint.Quantity.None;
            m_PreviewJumpValue = k_DefaultPreviewJumpValue;
            m_PreviewJumpHighArc = false;
        }

        // Inspector edits and script setters both end here: every value into its documented range, NaN to the default.
        void ClampSerializedValues()
        {
            PredictionSettings defaults = PredictionSettings.Default;
            m_TimeStep = Clamp(m_TimeStep, PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep, defaults.TimeStep);
            m_MaxSteps = Math.Max(PredictionLimits.MinSteps, Math.Min(PredictionLimits.MaxSteps, m_MaxSteps));
            m_MaxTime = Clamp(m_MaxTime, PredictionLimits.MinTimeStep, PredictionLimits.MaxPredictionTime, defaults.MaxTime);
            m_TerminalSpeed = Clamp(m_TerminalSpeed, 0f, PredictionLimits.MaxSpeed, 0f);
            m_RiseGravityMultiplier = Clamp(m_RiseGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier, 1f);
            m_FallGravityMultiplier = Clamp(m_FallGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier, 1f);
            m_ProbeOffset = new Vector2(Clamp(m_ProbeOffset.x, -k_MaxProbeExtent, k_MaxProbeExtent, 0f),
                Clamp(m_ProbeOffset.y, -k_MaxProbeExtent, k_MaxProbeExtent, 0f));
            m_ProbeRadius = Clamp(m_ProbeRadius, 0f, k_MaxProbeExtent, 0.5f);
            m_ProbeSize = new Vector2(Clamp(m_ProbeSize.x, 0f, k_MaxProbeExtent, 1f), Clamp(m_ProbeSize.y, 0f, k_MaxProbeExtent, 2f));
            m_MaxGroundAngle = Clamp(m_MaxGroundAngle, 0f, PredictionLimits.MaxGroundAngle, defaults.MaxGroundAngle);
            m_ImminentLeadTime = Clamp(m_ImminentLeadTime, 0f, PredictionLimits.MaxPredictionTime, 0.15f);
            m_PreviewBounces = Math.Max(0, Math.Min(MaxDrawnBounces, m_PreviewBounces));
            m_PreviewJumpValue = Clamp(m_PreviewJumpValue, 0f, PredictionLimits.MaxSpeed, k_DefaultPreviewJumpValue);
        }

        const float k_MaxProbeExtent = 1e4f; // world units; larger probes are a typo, not a character

        static float Clamp(float value, float min, float max, float fallback) =>
            float.IsNaN(value) ? fallback : value < min ? min : value > max ? max : value;
    }
}
