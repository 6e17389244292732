using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
#if TOUCHDOWN_2D_ANIMATION
using UnityEngine.U2D.IK;
#endif
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// What a <see cref="LandingLegRig"/> keeps per leg, and the leg's own work: the bones measured at rest, the smoothed planted
    /// target, this frame's pose from <see cref="LandingLegPose"/>, and turning the bones to it (the built-in analytic solver, or
    /// with 2D Animation a LimbSolver2D whose target is moved instead).
    /// </summary>
    struct LegState
    {
        const float k_RadiansToDegrees = (float)(180.0 / Math.PI);

        public float UpperLength;      // hip → knee (world units)
        public float LowerLength;      // knee → ankle (world units)
        public float HipOffset;        // degrees: the hip's Z rotation minus the world angle of hip → knee, at rest
        public float KneeOffset;       // degrees: the same for knee → ankle
        public float FootOffset;       // degrees: the ankle's Z rotation on flat ground, at rest
        public NVector2 AirDirection;  // unit hip → ankle at rest, facing +X
        public CriticalSpring2D Planted;        // ankle on the ground (world units)
        public CriticalSpring2D PlantedNormal;  // ground normal under it, smoothed like the position
        public LandingLegSolution Pose; // this frame's ankle target, foot rotation and solved bones
#if TOUCHDOWN_2D_ANIMATION
        public Transform SolverTarget; // the LimbSolver2D target the rig moves, or null
#endif

        /// <summary>Reads bone lengths and rest angles from the transforms as they are now (the rest pose, facing +X).</summary>
        /// <param name="leg">The leg's bones.</param>
        /// <param name="rig">Where a LimbSolver2D target is created when the solver has none (2D Animation only).</param>
        public static LegState Measure(LegChain leg, Transform rig)
        {
            Vector2 hip = leg.Hip.position, knee = leg.Knee.position, foot = leg.Foot.position;
            Vector2 upper = knee - hip, lower = foot - knee, whole = foot - hip;
            var state = new LegState
            {
                UpperLength = upper.magnitude,
                LowerLength = lower.magnitude,
                HipOffset = leg.Hip.eulerAngles.z - Degrees(upper),
                KneeOffset = leg.Knee.eulerAngles.z - Degrees(lower),
                FootOffset = leg.Foot.eulerAngles.z,
                AirDirection = whole.sqrMagnitude > 0f ? whole.normalized.ToNumerics() : new NVector2(0f, -1f),
                Pose = new LandingLegSolution(foot.ToNumerics(), new NVector2(0f, 1f), 0f,
                    new TwoBonePose(hip.ToNumerics(), knee.ToNumerics(), foot.ToNumerics(), 0f, 0f, TwoBoneIkStatus.Reached)),
            };
            state.Planted.Reset(foot.ToNumerics());
            state.PlantedNormal.Reset(new NVector2(0f, 1f));
#if TOUCHDOWN_2D_ANIMATION
            state.SolverTarget = SolverTargetFor(leg, rig);
#endif
            return state;
        }

        /// <summary>Moves the planted target toward a new foot placement (or jumps there when <paramref name="snap"/>).</summary>
        public void Plant(in FootTarget foot, float ankleHeight, float halfLife, float deltaTime, bool snap)
        {
            NVector2 ankle = LandingLegPose.PlantedAnkle(foot, ankleHeight);
            Planted.HalfLife = halfLife;
            PlantedNormal.HalfLife = halfLife;
            if (snap)
            {
                Planted.Reset(ankle);
                PlantedNormal.Reset(foot.Normal);
            }
            else
            {
                Planted.Step(ankle, deltaTime);
                PlantedNormal.Step(foot.Normal, deltaTime);
            }
        }

        /// <summary>
        /// Poses the leg (<see cref="LandingLegPose.Solve"/>): the air pose hangs from the hip along the rest direction, mirrored
        /// in X when facing −X, and blends into the smoothed planted ankle and normal by the weight.
        /// </summary>
        public void Compose(in LandingLegSettings settings, NVector2 hip, NVector2 up, float facing, float weight, BendDirection bend)
        {
            var direction = new NVector2(AirDirection.X * facing, AirDirection.Y);
            Pose = LandingLegPose.Solve(settings, hip, UpperLength, LowerLength, direction, Planted.Position, PlantedNormal.Position,
                up, weight, bend);
        }

#if TOUCHDOWN_2D_ANIMATION
        /// <summary>Turns the bones to this frame's pose, or moves the leg's LimbSolver2D target (and runs it when asked).</summary>
        public void Apply(LegChain leg, BendDirection bend, bool updateLimbSolver)
        {
            if (leg.LimbSolver != null && SolverTarget != null)
            {
                DriveLimbSolver(leg.LimbSolver, bend, leg.Foot.position.z, updateLimbSolver);
                return;
            }
            Apply(leg);
        }
#endif

        /// <summary>Turns the bones to this frame's pose (solved from the hip in <see cref="Compose"/>; nothing has moved it since).</summary>
        public void Apply(LegChain leg)
        {
            TwoBonePose pose = Pose.Ik;
            SetWorldZ(leg.Hip, pose.UpperAngle * k_RadiansToDegrees + HipOffset);
            SetWorldZ(leg.Knee, pose.LowerAngle * k_RadiansToDegrees + KneeOffset);
            SetWorldZ(leg.Foot, Pose.FootRotation * k_RadiansToDegrees + FootOffset);
        }

        static void SetWorldZ(Transform bone, float degrees)
        {
            Vector3 euler = bone.eulerAngles;
            bone.eulerAngles = new Vector3(euler.x, euler.y, degrees);
        }

        static float Degrees(Vector2 v) => (float)(Math.Atan2(v.y, v.x) * (180.0 / Math.PI));

#if TOUCHDOWN_2D_ANIMATION
        // LimbSolver2D bends counterclockwise unless flipped; its target must not sit below the chain, so it hangs off the rig.
        void DriveLimbSolver(LimbSolver2D solver, BendDirection bend, float z, bool update)
        {
            NVector2 target = Pose.Target;
            SolverTarget.position = new Vector3(target.X, target.Y, z);
            SetWorldZ(SolverTarget, Pose.FootRotation * k_RadiansToDegrees + FootOffset);
            solver.flip = bend == BendDirection.Clockwise;
            if (!update)
                return;
            if (!solver.isValid)
                solver.Initialize();
            solver.UpdateIK(1f);
        }

        // The chain's own target when it has one, else a new one under the rig (created once, when the rig starts).
        static Transform SolverTargetFor(LegChain leg, Transform rig)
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
                target.SetParent(rig, false);
                target.position = leg.Foot.position;
                chain.target = target;
            }
            return chain.target;
        }
#endif
    }
}
