using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown
{
    // Jump planning: the inverse of a prediction, with the same probe, settings and physics scene. Allocation-free per call.
    public sealed partial class LandingPredictor
    {
        static readonly Vector2 k_DefaultPreviewJumpTarget = new Vector2(4f, 0f);
        const float k_DefaultPreviewJumpValue = 8f;

        /// <summary>True when the Editor gizmo previews a jump plan to <see cref="PreviewJumpTarget"/>; nothing at runtime reads it.</summary>
        public bool PreviewJump { get => m_PreviewJump; set => m_PreviewJump = value; }

        /// <summary>The previewed jump's target relative to the body's position (world units); Editor gizmo only.</summary>
        public Vector2 PreviewJumpTarget { get => m_PreviewJumpTarget; set { if (IsFinite(value)) m_PreviewJumpTarget = value; } }

        /// <summary>The constraint of the previewed jump, from its serialized quantity, value and arc; Editor gizmo only.</summary>
        public JumpConstraint PreviewJumpConstraint
        {
            get
            {
                switch (m_PreviewJumpFixed)
                {
                    case JumpConstraint.Quantity.Speed: return JumpConstraint.Speed(m_PreviewJumpValue, m_PreviewJumpHighArc);
                    case JumpConstraint.Quantity.FlightTime: return JumpConstraint.FlightTime(m_PreviewJumpValue);
                    case JumpConstraint.Quantity.ApexHeight: return JumpConstraint.ApexHeight(m_PreviewJumpValue);
                    default: return JumpConstraint.MinimumSpeed();
                }
            }
            set
            {
                m_PreviewJumpFixed = value.Fixed;
                m_PreviewJumpValue = value.Value;
                m_PreviewJumpHighArc = value.HighArc;
                ClampSerializedValues();
            }
        }

        /// <summary>
        /// "With which velocity do I jump so that I first touch <paramref name="target"/>?" Plans from the Rigidbody2D's state now
        /// (its centre of mass, gravity scale and damping, <c>Physics2D.gravity</c>; its velocity is ignored) with this component's
        /// probe, settings and layers, so the arc is checked against the scene with the body's real shape. Changes neither
        /// <see cref="LastPrediction"/> nor the events. Never throws; costs a few predictions (see <see cref="PlannedJump.CastCount"/>).
        /// </summary>
        /// <param name="target">The point on a surface the body should touch first (world units): where its contact point lands.</param>
        /// <param name="constraint">What is held fixed: a launch speed, a flight time, an apex height, or nothing (the smallest speed).</param>
        /// <param name="jump">The plan; set <see cref="PlannedJump.Velocity"/> on the Rigidbody2D when it is found.</param>
        /// <returns>True when a velocity was found (<see cref="JumpPlanStatus.Found"/>).</returns>
        public bool TryPlanJump(Vector2 target, JumpConstraint constraint, out PlannedJump jump) =>
            TryPlanJump(CurrentPosition(), target, constraint, out jump, null, out _);

        /// <summary>
        /// As <see cref="TryPlanJump(Vector2, JumpConstraint, out PlannedJump)"/>, from <paramref name="launchPosition"/> instead of
        /// where the body is, and writes the planned arc (or the blocked one) into <paramref name="arc"/>.
        /// </summary>
        /// <param name="launchPosition">Where the body's position (<c>Rigidbody2D.position</c>, or the transform's without a body) starts (world units).</param>
        /// <param name="target">The point on a surface the body should touch first (world units).</param>
        /// <param name="constraint">What is held fixed.</param>
        /// <param name="jump">The plan.</param>
        /// <param name="arc">Caller-owned buffer for the arc of the body's position, as in <see cref="TryPredictLanding(Vector2, Vector2, out LandingPrediction, Vector3[], out int)"/>. May be null.</param>
        /// <param name="arcCount">Points written (0 when no arc was planned).</param>
        /// <returns>True when a velocity was found.</returns>
        public bool TryPlanJump(Vector2 launchPosition, Vector2 target, JumpConstraint constraint, out PlannedJump jump, Vector3[] arc, out int arcCount)
        {
            Rigidbody2D body = Body;
            LaunchState launch;
            Vector2 offset = Vector2.zero, centre;
            float rotation;
            if (body != null)
            {
                centre = body.worldCenterOfMass;
                offset = centre - body.position;
                rotation = body.rotation;
                launch = LaunchFor(body, launchPosition + offset, Vector2.zero, body.bodyType == RigidbodyType2D.Static);
            }
            else
            {
                centre = transform.position;
                rotation = transform.eulerAngles.z;
                launch = new LaunchState(launchPosition.ToNumerics(), NVector2.Zero, Physics2D.gravity.ToNumerics());
            }

            JumpPlan plan = Plan(launch, target.ToNumerics(), constraint, offset, rotation, centre);
            LandingPrediction landing = default;
            arcCount = 0;
            if (plan.Landing.Status != LandingStatus.None)
            {
                // Once more on its own, so the surface log still maps the contact to its Collider2D and the arc can be drawn.
                var flown = new LaunchState(launch.Position, plan.Velocity, launch.Gravity, launch.GravityScale, launch.LinearDamping);
                var none = new NoExtraAcceleration();
                landing = Run(flown, FlightSettings(), ref none, offset, rotation, centre, arc, out arcCount);
            }
            jump = new PlannedJump(plan, landing);
            return jump.IsFound;
        }

        // Cast as every prediction casts (BeginProbe), moving platforms included: the planner's predictions carry their query
        // times, so the plan and the replay of its velocity in TryPlanJump meet the same touch.
        JumpPlan Plan(in LaunchState launch, NVector2 target, in JumpConstraint constraint, Vector2 centerOfMassOffset, float rotation, Vector2 currentCentre)
        {
            PredictionSettings settings = FlightSettings();
            MovingPlatformCaster<BodyProbeCaster> caster = BeginProbe(centerOfMassOffset, rotation, currentCentre);
            return JumpPlanner.Plan(launch, target, constraint, settings, ref caster);
        }

        // The body's position now: Rigidbody2D.position, or the transform's without a body.
        Vector2 CurrentPosition()
        {
            Rigidbody2D body = Body;
            return body != null ? body.position : (Vector2)transform.position;
        }
    }
}
