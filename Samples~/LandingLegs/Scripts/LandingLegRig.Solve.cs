using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
#if TOUCHDOWN_2D_ANIMATION
using UnityEngine.U2D.IK;
#endif
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    // Turning the bones: the built-in analytic solver, or (2D Animation installed) a LimbSolver2D whose target the rig moves.
    public sealed partial class LandingLegRig
    {
        const float k_RadiansToDegrees = (float)(180.0 / Math.PI);

#if TOUCHDOWN_2D_ANIMATION
        [Header("2D Animation")]
        [SerializeField, Tooltip("Solve the legs' LimbSolver2D here, right after moving their targets. Off: an IKManager2D above them solves (order -2).")]
        bool m_UpdateLimbSolvers;

        /// <summary>True to run each leg's LimbSolver2D from the rig instead of leaving it to an IKManager2D.</summary>
        public bool UpdateLimbSolvers { get => m_UpdateLimbSolvers; set => m_UpdateLimbSolvers = value; }
#endif

        void Solve(LegChain leg, ref LegState state)
        {
#if TOUCHDOWN_2D_ANIMATION
            if (leg.LimbSolver != null && state.SolverTarget != null)
            {
                DriveLimbSolver(leg.LimbSolver, state, BendOf(leg), leg.Foot.position.z);
                return;
            }
#endif
            // The core solved the bones from this hip in Compose (nothing has moved it since).
            TwoBonePose pose = state.Pose.Ik;
            SetWorldZ(leg.Hip, pose.UpperAngle * k_RadiansToDegrees + state.HipOffset);
            SetWorldZ(leg.Knee, pose.LowerAngle * k_RadiansToDegrees + state.KneeOffset);
            SetWorldZ(leg.Foot, state.Pose.FootRotation * k_RadiansToDegrees + state.FootOffset);
        }

        static void SetWorldZ(Transform bone, float degrees)
        {
            Vector3 euler = bone.eulerAngles;
            bone.eulerAngles = new Vector3(euler.x, euler.y, degrees);
        }

#if TOUCHDOWN_2D_ANIMATION
        // LimbSolver2D bends counterclockwise unless flipped; its target must not sit below the chain, so it hangs off the rig.
        void DriveLimbSolver(LimbSolver2D solver, in LegState state, BendDirection bend, float z)
        {
            NVector2 target = state.Pose.Target;
            state.SolverTarget.position = new Vector3(target.X, target.Y, z);
            SetWorldZ(state.SolverTarget, state.Pose.FootRotation * k_RadiansToDegrees + state.FootOffset);
            solver.flip = bend == BendDirection.Clockwise;
            if (!m_UpdateLimbSolvers)
                return;
            if (!solver.isValid)
                solver.Initialize();
            solver.UpdateIK(1f);
        }
#endif

        void InitializeSolvers()
        {
#if TOUCHDOWN_2D_ANIMATION
            m_Front.SolverTarget = SolverTargetFor(m_FrontLeg);
            m_Back.SolverTarget = SolverTargetFor(m_BackLeg);
#endif
        }

#if TOUCHDOWN_2D_ANIMATION
        // The chain's own target when it has one, else a new one under the rig (created once, when the rig starts).
        Transform SolverTargetFor(LegChain leg)
        {
            LimbSolver2D solver = leg.LimbSolver;
            if (solver == null)
                return null;
            IKChain2D chain = solver.GetChain(0);
            if (chain.effector == null)
            {
                chain.effector = leg.Foot;
                solver.Initialize();
            }
            if (chain.target == null)
            {
                var target = new GameObject(leg.Foot.name + " IK Target").transform;
                target.SetParent(transform, false);
                target.position = leg.Foot.position;
                chain.target = target;
            }
            return chain.target;
        }
#endif
    }
}
