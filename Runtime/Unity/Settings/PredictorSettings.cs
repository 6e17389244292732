using System;
using UnityEngine;

namespace Touchdown
{
    // Every serialized setting of a LandingPredictor but the Editor-only previews, in one [Serializable] struct (Cinemachine's
    // LensSettings pattern): the field initializer and Reset assign Default, OnValidate and every script setter call Validate,
    // and Validate's fallbacks are Default's values, so each default is written once. The motion defaults come from the core's
    // PredictionSettings.Default; the casting and update defaults are written here. The tooltips and ranges are the inspector's.
    // Internal: scripts use the component's properties and LandingPredictor.Settings (the core struct it predicts with).
    [Serializable]
    internal struct PredictorSettings
    {
        [Header("Motion")]
        [Tooltip("Fixed Step replays Unity's physics step by step (follows a Rigidbody2D to float rounding). Analytic samples the closed-form parabola and refines the hit; Paper is the unrefined original method.")]
        public MotionModel Model;

        [Tooltip("Sampling step of the Analytic and Paper models (seconds). Fixed Step always uses Time.fixedDeltaTime.")]
        [Range(PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep)]
        public float TimeStep;

        [Tooltip("Most steps searched per prediction. The search also stops at Max Time.")]
        [Min(PredictionLimits.MinSteps)]
        public int MaxSteps;

        [Tooltip("Longest flight searched (seconds). Nothing farther ahead is reported.")]
        [Min(PredictionLimits.MinTimeStep)]
        public float MaxTime;

        [Tooltip("Largest fall speed along gravity your controller allows (world units per second). 0 = none, like a plain Rigidbody2D.")]
        [Min(0f)]
        public float TerminalSpeed;

        [Tooltip("Gravity multiplier your controller applies while the body rises. 1 = plain Rigidbody2D.")]
        [Range(0f, PredictionLimits.MaxGravityMultiplier)]
        public float RiseGravityMultiplier;

        [Tooltip("Gravity multiplier your controller applies while the body falls. 1 = plain Rigidbody2D.")]
        [Range(0f, PredictionLimits.MaxGravityMultiplier)]
        public float FallGravityMultiplier;

        [Header("Casting")]
        [Tooltip("Layers the body can land on.")]
        public LayerMask GroundLayers;

        [Tooltip("What is swept along the path: a ray from the probe offset (a foot), a circle, capsule or box, or the body's own attached colliders (matches physics contacts).")]
        public CastShape CastShape;

        [Tooltip("Ray origin or shape centre relative to the body's position, in world units, rotated with the body. Not used by Attached Colliders.")]
        public Vector2 ProbeOffset;

        [Tooltip("Circle radius (world units).")]
        [Min(0f)]
        public float ProbeRadius;

        [Tooltip("Capsule or box size: total width and height (world units).")]
        public Vector2 ProbeSize;

        [Tooltip("Capsule axis.")]
        public CapsuleDirection2D CapsuleDirection;

        [Tooltip("Steepest surface counted as ground (degrees from up). Steeper is a wall, facing down a ceiling.")]
        [Range(0f, PredictionLimits.MaxGroundAngle)]
        public float MaxGroundAngle;

        [Tooltip("Also land on trigger colliders. Off: triggers are ignored.")]
        public bool IncludeTriggers;

        [Tooltip("Treat PlatformEffector2D one-way platforms like physics does: passed from below, landed on from above.")]
        public bool OneWayPlatforms;

        [Header("Updates and events")]
        [Tooltip("Every Fixed Update: refresh the prediction from the body before each physics step. Manual: only when a script asks.")]
        public PredictionUpdateMode UpdateMode;

        [Tooltip("LandingImminent fires once per flight when the time to land drops to this (seconds).")]
        [Min(0f)]
        public float ImminentLeadTime;

        // Larger probes are a typo, not a character (world units).
        internal const float MaxProbeExtent = 1e4f;

        /// <summary>The defaults of a new component: the core's motion defaults (no terminal speed: 0) and the casting defaults.</summary>
        public static PredictorSettings Default
        {
            get
            {
                PredictionSettings core = PredictionSettings.Default;
                return new PredictorSettings
                {
                    Model = core.Model,
                    TimeStep = core.TimeStep,
                    MaxSteps = core.MaxSteps,
                    MaxTime = core.MaxTime,
                    TerminalSpeed = core.TerminalSpeed,
                    RiseGravityMultiplier = core.RiseGravityMultiplier,
                    FallGravityMultiplier = core.FallGravityMultiplier,
                    GroundLayers = Physics2D.DefaultRaycastLayers,
                    CastShape = CastShape.AttachedColliders,
                    ProbeOffset = Vector2.zero,
                    ProbeRadius = 0.5f,
                    ProbeSize = new Vector2(1f, 2f),
                    CapsuleDirection = CapsuleDirection2D.Vertical,
                    MaxGroundAngle = core.MaxGroundAngle,
                    IncludeTriggers = false,
                    OneWayPlatforms = true,
                    UpdateMode = PredictionUpdateMode.EveryFixedUpdate,
                    ImminentLeadTime = 0.15f,
                };
            }
        }

        /// <summary>
        /// Clamps every number into its documented range (the inspector's ranges, <see cref="PredictionLimits"/>); NaN becomes the
        /// <see cref="Default"/> value. Enum values are left as they are: an undefined one gives a prediction status, not a clamp.
        /// </summary>
        public void Validate()
        {
            PredictorSettings d = Default;
            TimeStep = Clamp(TimeStep, PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep, d.TimeStep);
            MaxSteps = Math.Max(PredictionLimits.MinSteps, Math.Min(PredictionLimits.MaxSteps, MaxSteps));
            MaxTime = Clamp(MaxTime, PredictionLimits.MinTimeStep, PredictionLimits.MaxPredictionTime, d.MaxTime);
            TerminalSpeed = Clamp(TerminalSpeed, 0f, PredictionLimits.MaxSpeed, d.TerminalSpeed);
            RiseGravityMultiplier = Clamp(RiseGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier, d.RiseGravityMultiplier);
            FallGravityMultiplier = Clamp(FallGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier, d.FallGravityMultiplier);
            ProbeOffset = Clamp(ProbeOffset, -MaxProbeExtent, d.ProbeOffset);
            ProbeRadius = Clamp(ProbeRadius, 0f, MaxProbeExtent, d.ProbeRadius);
            ProbeSize = Clamp(ProbeSize, 0f, d.ProbeSize);
            MaxGroundAngle = Clamp(MaxGroundAngle, 0f, PredictionLimits.MaxGroundAngle, d.MaxGroundAngle);
            ImminentLeadTime = Clamp(ImminentLeadTime, 0f, PredictionLimits.MaxPredictionTime, d.ImminentLeadTime);
        }

        internal static float Clamp(float value, float min, float max, float fallback) =>
            float.IsNaN(value) ? fallback : value < min ? min : value > max ? max : value;

        // Each component into [min, MaxProbeExtent].
        static Vector2 Clamp(Vector2 value, float min, Vector2 fallback) =>
            new Vector2(Clamp(value.x, min, MaxProbeExtent, fallback.x), Clamp(value.y, min, MaxProbeExtent, fallback.y));
    }
}
