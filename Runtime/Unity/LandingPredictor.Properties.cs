using UnityEngine;

namespace Touchdown
{
    // Script access to the serialized settings (PredictorSettings). Setters never throw: values are clamped exactly as the inspector
    // clamps them, and a setting that shapes the path retires the kept path (LastPath) of the old settings; the update mode, the
    // lead time and the previews keep it.
    public sealed partial class LandingPredictor
    {
        /// <summary>How the path is generated (default <see cref="MotionModel.FixedStep"/>, matching Unity physics).</summary>
        public MotionModel Model { get => m_Settings.Model; set { m_Settings.Model = value; PathSettingChanged(); } }

        /// <summary>Sampling step of the analytic and paper models (seconds, [0.0001, 1]). The fixed-step model uses <c>Time.fixedDeltaTime</c>.</summary>
        public float TimeStep { get => m_Settings.TimeStep; set { m_Settings.TimeStep = value; PathSettingChanged(); } }

        /// <summary>Most steps searched, [1, 100 000].</summary>
        public int MaxSteps { get => m_Settings.MaxSteps; set { m_Settings.MaxSteps = value; PathSettingChanged(); } }

        /// <summary>Longest flight searched (seconds, up to 600).</summary>
        public float MaxTime { get => m_Settings.MaxTime; set { m_Settings.MaxTime = value; PathSettingChanged(); } }

        /// <summary>Largest fall speed along gravity (world units per second); 0 means none.</summary>
        public float TerminalSpeed { get => m_Settings.TerminalSpeed; set { m_Settings.TerminalSpeed = value; PathSettingChanged(); } }

        /// <summary>Gravity multiplier while rising, [0, 100].</summary>
        public float RiseGravityMultiplier { get => m_Settings.RiseGravityMultiplier; set { m_Settings.RiseGravityMultiplier = value; PathSettingChanged(); } }

        /// <summary>Gravity multiplier while falling, [0, 100].</summary>
        public float FallGravityMultiplier { get => m_Settings.FallGravityMultiplier; set { m_Settings.FallGravityMultiplier = value; PathSettingChanged(); } }

        /// <summary>Layers the body can land on (default: all but Ignore Raycast).</summary>
        public LayerMask GroundLayers { get => m_Settings.GroundLayers; set { m_Settings.GroundLayers = value; PathSettingChanged(); } }

        /// <summary>What is swept along the path (default <see cref="Touchdown.CastShape.AttachedColliders"/>).</summary>
        public CastShape CastShape { get => m_Settings.CastShape; set { m_Settings.CastShape = value; PathSettingChanged(); } }

        /// <summary>Ray origin or shape centre relative to the body's position (world units, rotated with the body).</summary>
        public Vector2 ProbeOffset { get => m_Settings.ProbeOffset; set { m_Settings.ProbeOffset = value; PathSettingChanged(); } }

        /// <summary>Circle radius (world units); 0 makes the circle probe unsupported.</summary>
        public float ProbeRadius { get => m_Settings.ProbeRadius; set { m_Settings.ProbeRadius = value; PathSettingChanged(); } }

        /// <summary>Capsule or box size (total width and height, world units); a zero side makes the probe unsupported.</summary>
        public Vector2 ProbeSize { get => m_Settings.ProbeSize; set { m_Settings.ProbeSize = value; PathSettingChanged(); } }

        /// <summary>Capsule axis.</summary>
        public CapsuleDirection2D CapsuleDirection { get => m_Settings.CapsuleDirection; set { m_Settings.CapsuleDirection = value; PathSettingChanged(); } }

        /// <summary>Steepest surface counted as ground (degrees from up, [0, 89]).</summary>
        public float MaxGroundAngle { get => m_Settings.MaxGroundAngle; set { m_Settings.MaxGroundAngle = value; PathSettingChanged(); } }

        /// <summary>True to land on trigger colliders too (default false).</summary>
        public bool IncludeTriggers { get => m_Settings.IncludeTriggers; set { m_Settings.IncludeTriggers = value; PathSettingChanged(); } }

        /// <summary>True to pass one-way PlatformEffector2D surfaces from their open side, as physics does (default true).</summary>
        public bool OneWayPlatforms { get => m_Settings.OneWayPlatforms; set { m_Settings.OneWayPlatforms = value; PathSettingChanged(); } }

        /// <summary>When the component refreshes <see cref="LastPrediction"/> on its own.</summary>
        public PredictionUpdateMode UpdateMode { get => m_Settings.UpdateMode; set { m_Settings.UpdateMode = value; ClampSerializedValues(); } }

        /// <summary><see cref="LandingImminent"/> fires once per flight when the time to land drops to this (seconds, ≥ 0).</summary>
        public float ImminentLeadTime { get => m_Settings.ImminentLeadTime; set { m_Settings.ImminentLeadTime = value; ClampSerializedValues(); } }

        /// <summary>
        /// The launch velocity (world units per second) the Editor gizmo previews while the body is not moving; nothing at runtime
        /// reads it. A value with a NaN or infinite component is ignored (the previous value stays).
        /// </summary>
        public Vector2 PreviewLaunchVelocity
        {
            get => m_PreviewLaunchVelocity;
            set
            {
                if (IsFinite(value))
                    m_PreviewLaunchVelocity = value;
            }
        }

        /// <summary>Bounces the Editor gizmo draws past the first contact, [0, <see cref="MaxDrawnBounces"/>]; 0 = first contact only. Nothing at runtime reads it.</summary>
        public int PreviewBounces { get => m_PreviewBounces; set { m_PreviewBounces = value; ClampSerializedValues(); } }
    }
}
