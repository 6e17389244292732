using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    // What the feet reach for each frame: the contact, the core's foot placement, the weight, the smoothed targets and the crouch.
    public sealed partial class LandingLegRig
    {
        const float k_FacingSpeed = 0.2f;        // world units per second of horizontal speed before the rig turns round
        const float k_ContactDueTime = 0.001f;   // seconds: a landing this close counts as touching down

        readonly PhysicsCastContext m_ProbeContext = new PhysicsCastContext(8);
        LegState m_Front;
        LegState m_Back;
        LandingFeet m_LastFeet;
        LegPhase m_Phase;
        float m_Weight;
        float m_CrouchSpeed;
        float m_PendingImpactSpeed;
        double m_ContactTime = double.NegativeInfinity;
        bool m_InFlight;
        bool m_FacingRight = true;
        bool m_Initialized;
        bool m_WarnedIncomplete;
        Vector2 m_LastBodyPosition;

        void UpdateFacing()
        {
            if (!m_FaceVelocity)
                return;
            Rigidbody2D body = m_Predictor.Body;
            if (body == null)
                return;
            float vx = body.GetLinearVelocity().x;
            if (vx > k_FacingSpeed)
                m_FacingRight = true;
            else if (vx < -k_FacingSpeed)
                m_FacingRight = false;
        }

        void Reach(float deltaTime)
        {
            LandingPrediction prediction = m_Predictor.LastPrediction;
            float timeToLand = m_Predictor.TimeToLand;
            Vector2 gravity = Gravity();
            bool reachable = prediction.SurfaceAngle <= m_MaxReachAngle; // touching or heading for a wall is not standing on it
            bool grounded = prediction.Status == LandingStatus.StartedInside && reachable;
            bool landing = prediction.Status == LandingStatus.Landed && reachable;

            // The feet ride along with the body while it stands (so walking does not drag them behind the spring); in flight the
            // targets stay put in the world and the body comes to them.
            Vector2 bodyPosition = transform.position;
            if (m_Phase == LegPhase.Grounded)
            {
                NVector2 carried = (bodyPosition - m_LastBodyPosition).ToNumerics();
                m_Front.Planted.Position += carried;
                m_Back.Planted.Position += carried;
            }
            m_LastBodyPosition = bodyPosition;

            float targetWeight = 0f;
            if (grounded || landing)
            {
                var contact = new LandingContact(prediction.Result.Point, prediction.Result.Normal,
                    grounded ? 0f : timeToLand, prediction.Result.ImpactVelocity, gravity.ToNumerics());
                // One exact ray per foot through the body's physics scene, skipping the body's own colliders.
                m_ProbeContext.Begin(PhysicsSceneOf(), m_Predictor.GroundLayers, false, m_Predictor.OneWayPlatforms,
                    m_Predictor.Body, transform, gameObject.layer);
                var caster = new PhysicsShapeCaster(m_ProbeContext, ProbeShape2D.Ray(Vector2.zero));
                LandingFootSettings settings = FootSettings;
                m_LastFeet = LandingFootPlacement.Place(ref caster, contact, settings);
                if (m_LastFeet.IsPlaced)
                {
                    targetWeight = m_LastFeet.Weight;
                    // While the weight falls (take-off) the feet keep their old footholds, so they lift off instead of sliding to
                    // the next landing. With nothing showing the old targets (weight 0) the new ones are taken at once; while the
                    // weight rises, the spring eases the targets toward a prediction that changed (another surface, a new step).
                    if (targetWeight >= m_Weight)
                    {
                        bool snap = m_Weight <= 0f;
                        FootTarget front = m_FacingRight ? m_LastFeet.Right : m_LastFeet.Left;
                        FootTarget back = m_FacingRight ? m_LastFeet.Left : m_LastFeet.Right;
                        float ankleHeight = LegSettings.AnkleHeight;
                        m_Front.Plant(front, ankleHeight, m_TargetHalfLife, deltaTime, snap);
                        m_Back.Plant(back, ankleHeight, m_TargetHalfLife, deltaTime, snap);
                    }
                    if (!grounded && timeToLand > k_ContactDueTime)
                        m_PendingImpactSpeed = m_LastFeet.NormalImpactSpeed;
                }
            }

            // Rises exactly along the core's curve; falls linearly over the release time (take-off, a landing that vanished).
            m_Weight = targetWeight >= m_Weight ? targetWeight : Math.Max(targetWeight, m_Weight - deltaTime / m_ReleaseTime);

            bool touching = grounded || (landing && timeToLand <= k_ContactDueTime);
            if (touching && m_InFlight)
            {
                m_ContactTime = Time.timeAsDouble;
                m_CrouchSpeed = m_PendingImpactSpeed;
            }
            m_InFlight = !touching;
            m_Phase = grounded ? LegPhase.Grounded : landing && m_Weight > 0f ? LegPhase.Reaching : LegPhase.Airborne;
        }

        // Both legs posed from the hips where the pelvis now is: the air pose blended into the planted feet by the weight, then IK.
        void Compose()
        {
            NVector2 up = Up();
            LandingLegSettings settings = LegSettings;
            m_Front.Compose(settings, HipOf(m_FrontLeg), up, FacingSign, m_Weight, BendOf(m_FrontLeg));
            m_Back.Compose(settings, HipOf(m_BackLeg), up, FacingSign, m_Weight, BendOf(m_BackLeg));
        }

        BendDirection BendOf(LegChain leg) => LandingLegPose.FacingBend(leg.Bend, m_FacingRight);

        static NVector2 HipOf(LegChain leg) => ((Vector2)leg.Hip.position).ToNumerics();

        NVector2 Up()
        {
            Vector2 gravity = Gravity();
            return -(gravity.sqrMagnitude > 0f ? gravity.normalized : Vector2.down).ToNumerics();
        }

        Vector2 Gravity()
        {
            Rigidbody2D body = m_Predictor.Body;
            return Physics2D.gravity * (body != null ? body.gravityScale : 1f);
        }

        // Scene.GetPhysicsScene2D throws instead of returning an invalid scene (see LandingPredictor): fall back to the default.
        PhysicsScene2D PhysicsSceneOf()
        {
            var scene = gameObject.scene;
            if (!scene.IsValid())
                return Physics2D.defaultPhysicsScene;
            try
            {
                return scene.GetPhysicsScene2D();
            }
            catch (Exception)
            {
                return Physics2D.defaultPhysicsScene;
            }
        }

        bool Initialize()
        {
            if (m_Predictor == null)
                TryGetComponent(out m_Predictor);
            if (m_Predictor == null || !m_FrontLeg.IsComplete || !m_BackLeg.IsComplete)
            {
                if (!m_WarnedIncomplete)
                    Debug.LogWarning("Landing Leg Rig needs a Landing Predictor and both legs' hip, knee and foot transforms.", this);
                m_WarnedIncomplete = true;
                return false;
            }
            InitializePelvis();
            m_Front = LegState.Measure(m_FrontLeg);
            m_Back = LegState.Measure(m_BackLeg);
            InitializeSolvers();
            m_LastBodyPosition = transform.position;
            m_Weight = 0f;
            m_Phase = LegPhase.Airborne;
            m_Initialized = true;
            return true;
        }
    }
}
