using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    public sealed partial class LandingLegRig
    {
        /// <summary>What the rig keeps per leg: the measured bones, the smoothed planted target and this frame's pose.</summary>
        struct LegState
        {
            public float UpperLength;      // hip → knee (world units)
            public float LowerLength;      // knee → ankle (world units)
            public float HipOffset;        // degrees: the hip's Z rotation minus the world angle of hip → knee, at rest
            public float KneeOffset;       // degrees: the same for knee → ankle
            public float FootOffset;       // degrees: the ankle's Z rotation on flat ground, at rest
            public NVector2 AirDirection;  // unit hip → ankle at rest, facing +X
            public CriticalSpring2D Planted;        // ankle on the ground (world units)
            public CriticalSpring2D PlantedNormal;  // ground normal under it, smoothed like the position
            public LandingLegSolution Pose; // this frame's ankle target, foot rotation and solved bones (from the core)
#if TOUCHDOWN_2D_ANIMATION
            public Transform SolverTarget; // the LimbSolver2D target the rig moves, or null
#endif

            /// <summary>Reads bone lengths and rest angles from the transforms as they are now (the rest pose, facing +X).</summary>
            public static LegState Measure(LegChain leg)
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
            /// Poses the leg with the core (<see cref="LandingLegPose.Solve"/>): the air pose hangs from the hip along the rest
            /// direction, mirrored in X when facing −X, and blends into the smoothed planted ankle and normal by the weight.
            /// </summary>
            public void Compose(in LandingLegSettings settings, NVector2 hip, NVector2 up, float facing, float weight, BendDirection bend)
            {
                var direction = new NVector2(AirDirection.X * facing, AirDirection.Y);
                Pose = LandingLegPose.Solve(settings, hip, UpperLength, LowerLength, direction, Planted.Position, PlantedNormal.Position,
                    up, weight, bend);
            }

            static float Degrees(Vector2 v) => (float)(Math.Atan2(v.y, v.x) * (180.0 / Math.PI));
        }
    }
}
