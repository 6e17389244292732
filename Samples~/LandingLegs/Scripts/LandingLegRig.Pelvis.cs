using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    // The pelvis: lowered by the crouch after touchdown, and by as much as the lower planted foot needs to be reached.
    public sealed partial class LandingLegRig
    {
        Vector3 m_PelvisRest;
        float m_CrouchDepth;
        float m_HipDrop;
        float m_PelvisOffset; // applied last frame: crouch + drop, along the pelvis parent's −Y

        /// <summary>How far the pelvis is lowered this frame so that the lower planted foot can be reached (world units, ≥ 0).</summary>
        public float HipDrop => m_HipDrop;

        void InitializePelvis()
        {
            m_PelvisOffset = 0f;
            if (m_Pelvis != null)
                m_PelvisRest = m_Pelvis.localPosition;
        }

        void RestPelvis()
        {
            m_PelvisOffset = 0f;
            m_CrouchDepth = 0f;
            m_HipDrop = 0f;
            if (m_Pelvis != null)
                m_Pelvis.localPosition = m_PelvisRest;
        }

        void UpdatePelvis()
        {
            float since = (float)(Time.timeAsDouble - m_ContactTime);
            m_CrouchDepth = FootSettings.CrouchDepth(since, m_CrouchSpeed);
            if (m_Pelvis == null)
            {
                m_HipDrop = 0f;
                return;
            }
            NVector2 up = Up();
            m_HipDrop = LandingLegPose.HipDrop(LegSettings, m_Weight, DropToReach(m_FrontLeg, m_Front, up), DropToReach(m_BackLeg, m_Back, up));
            m_PelvisOffset = m_CrouchDepth + m_HipDrop;
            m_Pelvis.localPosition = new Vector3(m_PelvisRest.x, m_PelvisRest.y - m_PelvisOffset, m_PelvisRest.z);
        }

        // The drop (≥ 0) that brings the planted ankle within the core's comfortable reach, from the hip with the pelvis at rest.
        float DropToReach(LegChain leg, in LegState state, NVector2 up)
        {
            NVector2 restHip = HipOf(leg) + up * m_PelvisOffset;
            return LandingLegPose.DropToReach(restHip, state.Planted.Position, up, state.UpperLength + state.LowerLength);
        }
    }
}
