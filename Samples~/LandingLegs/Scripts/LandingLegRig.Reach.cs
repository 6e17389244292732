using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    // The rig's per-frame work: what the feet reach for (the contact, the foot placement, the weight and the smoothed targets),
    // the crouch and hip drop that lower the pelvis, and the legs posed from the hips where the pelvis then is.
    public sealed partial class LandingLegRig
    {
        const float k_FacingSpeed = 0.2f;        // world units per second of horizontal speed before the rig turns round
        const float k_ContactDueTime = 0.001f;   // seconds: a landing this close counts as touching down
        const int k_ProbeHits = 8;               // raycast results kept per foot probe (the body's own colliders are skipped)

        readonly RaycastHit2D[] m_ProbeHits = new RaycastHit2D[k_ProbeHits];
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
        Vector3 m_PelvisRest;
        float m_CrouchDepth;
        float m_HipDrop;
        float m_PelvisOffset; // applied last frame: crouch + drop, along the pelvis parent's −Y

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
            m_PelvisOffset = 0f;
            if (m_Pelvis != null)
                m_PelvisRest = m_Pelvis.localPosition;
            m_Front = LegState.Measure(m_FrontLeg, transform);
            m_Back = LegState.Measure(m_BackLeg, transform);
            m_LastBodyPosition = transform.position;
            m_Weight = 0f;
            m_Phase = LegPhase.Airborne;
            m_Initialized = true;
            return true;
        }

        void UpdateFacing()
        {
            if (!m_FaceVelocity)
                return;
            Rigidbody2D body = m_Predictor.Body;
            if (body == null)
                return;
            float vx = BodyVelocity.Get(body).x;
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
            bool reachable = prediction.SurfaceAngle <= m_Legs.MaxReachAngle; // touching or heading for a wall is not standing on it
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
                var contact = new LandingContact(prediction.Point.ToNumerics(), prediction.Normal.ToNumerics(),
                    grounded ? 0f : timeToLand, prediction.ImpactVelocity.ToNumerics(), gravity.ToNumerics());
                // One exact ray per foot through the body's physics scene, skipping the body's own colliders.
                var caster = new FootProbeCaster(PhysicsSceneOf(), m_Predictor.GroundLayers, m_Predictor.Body, transform, m_ProbeHits);
                m_LastFeet = LandingFootPlacement.Place(ref caster, contact, m_Feet);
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
                        m_Front.Plant(front, m_Legs.AnkleHeight, m_Legs.TargetHalfLife, deltaTime, snap);
                        m_Back.Plant(back, m_Legs.AnkleHeight, m_Legs.TargetHalfLife, deltaTime, snap);
                    }
                    if (!grounded && timeToLand > k_ContactDueTime)
                        m_PendingImpactSpeed = m_LastFeet.NormalImpactSpeed;
                }
            }

            // Rises exactly along the curve; falls linearly over the release time (take-off, a landing that vanished).
            float release = Math.Max(m_Legs.ReleaseTime, LandingLegSettings.MinReleaseTime);
            m_Weight = targetWeight >= m_Weight ? targetWeight : Math.Max(targetWeight, m_Weight - deltaTime / release);

            bool touching = grounded || (landing && timeToLand <= k_ContactDueTime);
            if (touching && m_InFlight)
            {
                m_ContactTime = Time.timeAsDouble;
                m_CrouchSpeed = m_PendingImpactSpeed;
            }
            m_InFlight = !touching;
            m_Phase = grounded ? LegPhase.Grounded : landing && m_Weight > 0f ? LegPhase.Reaching : LegPhase.Airborne;
        }

        // The pelvis: lowered by the crouch after touchdown, and by as much as the lower planted foot needs to be reached.
        void UpdatePelvis()
        {
            float since = (float)(Time.timeAsDouble - m_ContactTime);
            m_CrouchDepth = m_Feet.CrouchDepth(since, m_CrouchSpeed);
            if (m_Pelvis == null)
            {
                m_HipDrop = 0f;
                return;
            }
            NVector2 up = Up();
            m_HipDrop = LandingLegPose.HipDrop(m_Legs, m_Weight, DropToReach(m_FrontLeg, m_Front, up), DropToReach(m_BackLeg, m_Back, up));
            m_PelvisOffset = m_CrouchDepth + m_HipDrop;
            m_Pelvis.localPosition = new Vector3(m_PelvisRest.x, m_PelvisRest.y - m_PelvisOffset, m_PelvisRest.z);
        }

        void RestPelvis()
        {
            m_PelvisOffset = 0f;
            m_CrouchDepth = 0f;
            m_HipDrop = 0f;
            if (m_Pelvis != null)
                m_Pelvis.localPosition = m_PelvisRest;
        }

        // The drop (≥ 0) that brings the planted ankle within comfortable reach, from the hip with the pelvis at rest.
        float DropToReach(LegChain leg, in LegState state, NVector2 up)
        {
            NVector2 restHip = HipOf(leg) + up * m_PelvisOffset;
            return LandingLegPose.DropToReach(restHip, state.Planted.Position, up, state.UpperLength + state.LowerLength);
        }

        // Both legs posed from the hips where the pelvis now is: the air pose blended into the planted feet by the weight, then IK.
        void Compose()
        {
            NVector2 up = Up();
            m_Front.Compose(m_Legs, HipOf(m_FrontLeg), up, FacingSign, m_Weight, BendOf(m_FrontLeg));
            m_Back.Compose(m_Legs, HipOf(m_BackLeg), up, FacingSign, m_Weight, BendOf(m_BackLeg));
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
    }
}
