using UnityEngine;

namespace Touchdown
{
    // Script access to the serialized settings. Setters never throw: values are clamped exactly as the inspector clamps them.
    public sealed partial class LandingPredictor
    {
        /// <summary>How the path is generated (default <see cref="MotionModel.FixedStep"/>, matching Unity physics).</summary>
        public MotionModel Model { get => m_MotionModel; set => m_MotionModel = value; }

        /// <summary>Sampling step of the analytic and paper models (seconds, [<see cref="PredictionLimits.MinTimeStep"/>, <see cref="PredictionLimits.MaxTimeStep"/>]). The fixed-step model uses <c>Time.fixedDeltaTime</c>.</summary>
        public float TimeStep { get => m_TimeStep; set { m_TimeStep = value; ClampSerializedValues(); } }

        /// <summary>Most steps searched, [<see cref="PredictionLimits.MinSteps"/>, <see cref="PredictionLimits.MaxSteps"/>].</summary>
        public int MaxSteps { get => m_MaxSteps; set { m_MaxSteps = value; ClampSerializedValues(); } }

        /// <summary>Longest flight searched (seconds, up to <see cref="PredictionLimits.MaxPredictionTime"/>).</summary>
        public float MaxTime { get => m_MaxTime; set { m_MaxTime = value; ClampSerializedValues(); } }

        /// <summary>Largest fall speed along gravity (world units per second); 0 means none.</summary>
        public float TerminalSpeed { get => m_TerminalSpeed; set { m_TerminalSpeed = value; ClampSerializedValues(); } }

        /// <summary>Gravity multiplier while rising, [0, <see cref="PredictionLimits.MaxGravityMultiplier"/>].</summary>
        public float RiseGravityMultiplier { get => m_RiseGravityMultiplier; set { m_RiseGravityMultiplier = value; ClampSerializedValues(); } }

        /// <summary>Gravity multiplier while falling, [0, <see cref="PredictionLimits.MaxGravityMultiplier"/>].</summary>
        public float FallGravityMultiplier { get => m_FallGravityMultiplier; set { m_FallGravityMultiplier = value; ClampSerializedValues(); } }

        /// <summary>Layers the body can land on (default: all but Ignore Raycast).</summary>
        public LayerMask GroundLayers { get => m_GroundLayers; set => m_GroundLayers = value; }

        /// <summary>What is swept along the path (default <see cref="Touchdown.CastShape.AttachedColliders"/>).</summary>
        public CastShape CastShape { get => m_CastShape; set => m_CastShape = value; }

        /// <summary>Ray origin or shape centre relative to the body's position (world units, rotated with the body).</summary>
        public Vector2 ProbeOffset { get => m_ProbeOffset; set { m_ProbeOffset = value; ClampSerializedValues(); } }

        /// <summary>Circle radius (world units); 0 makes the circle probe unsupported.</summary>
        public float ProbeRadius { get => m_ProbeRadius; set { m_ProbeRadius = value; ClampSerializedValues(); } }

        /// <summary>Capsule or box size (total width and height, world units); a zero side makes the probe unsupported.</summary>
        public Vector2 ProbeSize { get => m_ProbeSize; set { m_ProbeSize = value; ClampSerializedValues(); } }

        /// <summary>Capsule axis.</summary>
        public CapsuleDirection2D CapsuleDirection { get => m_CapsuleDirection; set => m_CapsuleDirection = value; }

        /// <summary>Steepest surface counted as ground (degrees from up, [0, <see cref="PredictionLimits.MaxGroundAngle"/>]).</summary>
        public float MaxGroundAngle { get => m_MaxGroundAngle; set { m_MaxGroundAngle = value; ClampSerializedValues(); } }

        /// <summary>True to land on trigger colliders too (default false).</summary>
        public bool IncludeTriggers { get => m_IncludeTriggers; set => m_IncludeTriggers = value; }

        /// <summary>True to pass one-way PlatformEffector2D surfaces from their open side, as physics does (default true).</summary>
        public bool OneWayPlatforms { get => m_OneWayPlatforms; set => m_OneWayPlatforms = value; }

        /// <summary>When the component refreshes <see cref="LastPrediction"/> on its own.</summary>
        public PredictionUpdateMode UpdateMode { get => m_UpdateMode; set => m_UpdateMode = value; }

        /// <summary><see cref="LandingImminent"/> fires once per flight when the time to land drops to this (seconds, ≥ 0).</summary>
        public float ImminentLeadTime { get => m_ImminentLeadTime; set { m_ImminentLeadTime = value; ClampSerializedValues(); } }

        /// <summary>The launch velocity (world units per second) the Editor gizmo previews while the body is not moving; nothing at runtime reads it.</summary>
        public Vector2 PreviewLaunchVelocity { get => m_PreviewLaunchVelocity; set => m_PreviewLaunchVelocity = value; }

        /// <summary>Bounces the Editor gizmo draws past the first contact, [0, <see cref="MaxDrawnBounces"/>]; 0 = first contact only. Nothing at runtime reads it.</summary>
        public int PreviewBounces { get => m_PreviewBounces; set { m_PreviewBounces = value; ClampSerializedValues(); } }
    }
}
