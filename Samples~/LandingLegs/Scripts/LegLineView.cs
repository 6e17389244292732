using System;
using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// Draws one leg of a <see cref="LandingLegRig"/> with two LineRenderers, so the sample needs no sprites: the leg through hip,
    /// knee and ankle, and the sole under the ankle (turned with the foot, toes toward the facing side). Runs late
    /// (execution order 100), after the rig and any IKManager2D have posed the bones. Allocates nothing per frame.
    /// </summary>
    [AddComponentMenu("Touchdown/Samples/Leg Line View")]
    [DefaultExecutionOrder(100)]
    public sealed class LegLineView : MonoBehaviour
    {
        [SerializeField, Tooltip("The rig whose leg is drawn (for the facing side).")]
        LandingLegRig m_Rig;

        [SerializeField, Tooltip("True: the rig's front leg. False: its back leg.")]
        bool m_Front = true;

        [SerializeField, Tooltip("Draws hip → knee → ankle (3 positions, world space).")]
        LineRenderer m_Leg;

        [SerializeField, Tooltip("Draws the sole, heel → toe (2 positions, world space).")]
        LineRenderer m_Sole;

        [SerializeField, Tooltip("Sole length from the heel to the toe (world units).")]
        [Min(0f)]
        float m_SoleLength = 0.26f;

        /// <summary>Sets the view up from code.</summary>
        /// <param name="rig">The rig.</param>
        /// <param name="front">True for the front leg.</param>
        /// <param name="leg">Line for the leg (its position count is set here).</param>
        /// <param name="sole">Line for the sole (drawn the rig's Ankle Height below the ankle).</param>
        public void Configure(LandingLegRig rig, bool front, LineRenderer leg, LineRenderer sole)
        {
            m_Rig = rig;
            m_Front = front;
            m_Leg = leg;
            m_Sole = sole;
        }

        void LateUpdate()
        {
            if (m_Rig == null || m_Leg == null)
                return;
            LegChain leg = m_Front ? m_Rig.FrontLeg : m_Rig.BackLeg;
            if (leg == null || !leg.IsComplete)
                return;
            m_Leg.positionCount = 3;
            m_Leg.SetPosition(0, leg.Hip.position);
            m_Leg.SetPosition(1, leg.Knee.position);
            m_Leg.SetPosition(2, leg.Foot.position);
            if (m_Sole == null)
                return;

            // The sole lies along the foot's local +X (its "up" is the ground normal), a third behind the ankle, the rest ahead.
            float radians = leg.Foot.eulerAngles.z * (MathF.PI / 180f);
            var along = new Vector2(MathF.Cos(radians), MathF.Sin(radians)) * m_Rig.FacingSign;
            var up = new Vector2(-MathF.Sin(radians), MathF.Cos(radians));
            Vector2 ankle = leg.Foot.position;
            Vector2 sole = ankle - up * m_Rig.LegSettings.AnkleHeight;
            float z = leg.Foot.position.z;
            Vector2 heel = sole - along * (m_SoleLength / 3f);
            Vector2 toe = sole + along * (2f * m_SoleLength / 3f);
            m_Sole.positionCount = 2;
            m_Sole.SetPosition(0, new Vector3(heel.x, heel.y, z));
            m_Sole.SetPosition(1, new Vector3(toe.x, toe.y, z));
        }
    }
}
