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

        // Motion, casting and update settings: one struct, one default, one validation (PredictorSettings). Drawn inline by the
        // inspector, its fields under their own headers.
        [SerializeField]
        PredictorSettings m_Settings = PredictorSettings.Default;

        // Serialized in every build so the serialization layout is the same in the Editor and in players
        // (an #if UNITY_EDITOR field breaks asset loading without type trees); only the Editor gizmo reads it.
        [SerializeField, Tooltip("Editor preview only: launch velocity (world units per second) the gizmo previews in Edit Mode, when the body is not moving. Never used at runtime.")]
        Vector2 m_PreviewLaunchVelocity = k_DefaultPreviewLaunchVelocity;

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

        static readonly Vector2 k_DefaultPreviewLaunchVelocity = new Vector2(4f, 6f);

        // The settings the last OnValidate left (not serialized): an inspector edit that changed none of the path's fields keeps LastPath.
        PredictorSettings m_ValidatedSettings;
        bool m_HasValidatedSettings;

        void Reset() => RestoreDefaults();

        // An inspector edit may have changed anything: the kept path is retired unless only fields that do not shape the path
        // (update mode, imminent lead time, the Editor previews) differ from the last validated values.
        void OnValidate()
        {
            PredictorSettings before = m_ValidatedSettings;
            ClampSerializedValues();
            if (!m_HasValidatedSettings || !SamePath(before, m_Settings))
                ForgetLastPath();
            m_ValidatedSettings = m_Settings;
            m_HasValidatedSettings = true;
        }

        void FixedUpdate()
        {
            if (m_Settings.UpdateMode == PredictionUpdateMode.EveryFixedUpdate)
                TryPredictLanding(out _);
        }

        /// <summary>Puts every serialized setting back to its default (what <c>Reset</c> in the inspector does).</summary>
        public void RestoreDefaults()
        {
            m_Settings = PredictorSettings.Default;
            m_PreviewLaunchVelocity = k_DefaultPreviewLaunchVelocity;
            m_PreviewBounces = 0;
            m_PreviewJump = false;
            m_PreviewJumpTarget = k_DefaultPreviewJumpTarget;
            m_PreviewJumpFixed = JumpConstraint.Quantity.None;
            m_PreviewJumpValue = k_DefaultPreviewJumpValue;
            m_PreviewJumpHighArc = false;
            ForgetLastPath();
        }

        // Inspector edits and script setters both end here: every value into its documented range, NaN to the default (a
        // non-finite preview vector too). Clamping alone keeps the kept path: a setting that shapes the path retires it itself
        // (PathSettingChanged), so changing the update mode, the lead time or a preview does not make the renderer predict again.
        void ClampSerializedValues()
        {
            m_Settings.Validate();
            m_PreviewBounces = Math.Max(0, Math.Min(MaxDrawnBounces, m_PreviewBounces));
            m_PreviewJumpValue = PredictorSettings.Clamp(m_PreviewJumpValue, 0f, PredictionLimits.MaxSpeed, k_DefaultPreviewJumpValue);
            if (!IsFinite(m_PreviewLaunchVelocity))
                m_PreviewLaunchVelocity = k_DefaultPreviewLaunchVelocity;
            if (!IsFinite(m_PreviewJumpTarget))
                m_PreviewJumpTarget = k_DefaultPreviewJumpTarget;
        }

        // A setter of a field that shapes the path: clamp, then drop the kept path, another settings' answer now.
        void PathSettingChanged()
        {
            ClampSerializedValues();
            ForgetLastPath();
        }

        // Whether two settings predict the same path: all fields but UpdateMode and ImminentLeadTime, which only say when to
        // predict and when to raise LandingImminent.
        static bool SamePath(in PredictorSettings a, in PredictorSettings b) =>
            a.Model == b.Model && a.TimeStep == b.TimeStep && a.MaxSteps == b.MaxSteps && a.MaxTime == b.MaxTime
            && a.TerminalSpeed == b.TerminalSpeed && a.RiseGravityMultiplier == b.RiseGravityMultiplier
            && a.FallGravityMultiplier == b.FallGravityMultiplier && a.GroundLayers.value == b.GroundLayers.value
            && a.CastShape == b.CastShape && a.ProbeOffset == b.ProbeOffset && a.ProbeRadius == b.ProbeRadius
            && a.ProbeSize == b.ProbeSize && a.CapsuleDirection == b.CapsuleDirection && a.MaxGroundAngle == b.MaxGroundAngle
            && a.IncludeTriggers == b.IncludeTriggers && a.OneWayPlatforms == b.OneWayPlatforms;

        static bool IsFinite(Vector2 v) =>
            !float.IsNaN(v.x) && !float.IsInfinity(v.x) && !float.IsNaN(v.y) && !float.IsInfinity(v.y);
    }
}
