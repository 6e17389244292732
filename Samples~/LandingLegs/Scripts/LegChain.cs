using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
#if TOUCHDOWN_2D_ANIMATION
using UnityEngine.U2D.IK;
#endif

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// One two-bone leg of a <see cref="LandingLegRig"/>: the hip, knee and foot (ankle) transforms, hip → knee → foot in the
    /// hierarchy, and the side the knee bends to. The bone lengths are measured from the transforms when the rig starts.
    /// With 2D Animation installed, a LimbSolver2D can be given instead of letting the rig turn the bones itself.
    /// </summary>
    [Serializable]
    public sealed class LegChain
    {
        [SerializeField, Tooltip("Upper bone: rotated so it points at the knee. Its position is the hip joint.")]
        Transform m_Hip;

        [SerializeField, Tooltip("Lower bone, a child of the hip: rotated so it points at the foot.")]
        Transform m_Knee;

        [SerializeField, Tooltip("The ankle, a child of the knee: the end the IK places, turned to the ground under it.")]
        Transform m_Foot;

        [SerializeField, Tooltip("Which way the knee bends while the character faces +X. Counter Clockwise puts the knee of a hanging leg toward +X (forward).")]
        BendDirection m_Bend = BendDirection.CounterClockwise;

#if TOUCHDOWN_2D_ANIMATION
        [SerializeField, Tooltip("Optional (2D Animation): a LimbSolver2D whose effector is the foot. The rig then moves the solver's target instead of turning the bones.")]
        LimbSolver2D m_LimbSolver;
#endif

        /// <summary>An empty leg (for Unity's serializer); assign the transforms in the inspector.</summary>
        public LegChain()
        {
        }

        /// <summary>A leg made in code.</summary>
        /// <param name="hip">Upper bone, whose position is the hip joint.</param>
        /// <param name="knee">Lower bone, a child of <paramref name="hip"/>.</param>
        /// <param name="foot">Ankle, a child of <paramref name="knee"/>.</param>
        /// <param name="bend">Knee side while facing +X.</param>
        public LegChain(Transform hip, Transform knee, Transform foot, BendDirection bend)
        {
            m_Hip = hip;
            m_Knee = knee;
            m_Foot = foot;
            m_Bend = bend;
        }

        /// <summary>Upper bone (its position is the hip joint); null when unassigned.</summary>
        public Transform Hip => m_Hip;

        /// <summary>Lower bone (its position is the knee joint); null when unassigned.</summary>
        public Transform Knee => m_Knee;

        /// <summary>Ankle (the end the IK places); null when unassigned.</summary>
        public Transform Foot => m_Foot;

        /// <summary>Knee side while the character faces +X; mirrored when it faces −X.</summary>
        public BendDirection Bend => m_Bend;

        /// <summary>True when hip, knee and foot are all assigned.</summary>
        public bool IsComplete => m_Hip != null && m_Knee != null && m_Foot != null;

#if TOUCHDOWN_2D_ANIMATION
        /// <summary>The LimbSolver2D that solves this leg instead of the rig (2D Animation installed); null to use the rig's solver.</summary>
        public LimbSolver2D LimbSolver { get => m_LimbSolver; set => m_LimbSolver = value; }
#endif
    }
}
