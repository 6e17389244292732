using System.Numerics;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Cli
{
    /// <summary>
    /// The Landing Legs sample's character rig (Samples~/LandingLegs: the character's dimensions and the rig's default settings), posed with the
    /// real core as the sample's rig does it: <see cref="LandingFootPlacement"/> through a point <see cref="ReferenceCaster"/>, the
    /// weight from <see cref="LandingFootSettings.BlendWeight"/>, the crouch from <see cref="LandingFootSettings.CrouchPeakDepth"/>,
    /// and the hip drop, air-to-planted blend and <see cref="TwoBoneIk"/> from <see cref="LandingLegPose"/>. Only the figure's
    /// dimensions and the straight-down air pose are the CLI's own.
    /// </summary>
    internal static class LegRig
    {
        /// <summary>Hip joints above the sole (world units): the sample's hips sit 0.12 above the centre of a 1.6 m capsule.</summary>
        public const float HipAboveSole = 0.92f;

        /// <summary>Half the sample character's collider (a 0.5 × 1.6 m capsule), across and along up (world units).</summary>
        public const float FigureHalfWidth = 0.25f, FigureHalfHeight = 0.8f;

        /// <summary>Each hip sits this far in front of (front leg) or behind (back leg) the body's axis (world units).</summary>
        public const float HipSpacing = 0.04f;

        /// <summary>Upper and lower bone length (world units).</summary>
        public const float BoneLength = 0.44f;

        /// <summary>Ankle above the sole (world units): the sample rig's Ankle Height.</summary>
        public static float AnkleHeight => Legs.AnkleHeight;

        /// <summary>Torso centre and head centre above the sole (world units), and their sizes, as the sample draws them.</summary>
        public const float TorsoAboveSole = 1.10f, HeadAboveSole = 1.48f, TorsoWidth = 0.36f, TorsoHeight = 0.56f, HeadRadius = 0.12f;

        /// <summary>The sample rig's foot settings: the one source the rig's inspector also starts from.</summary>
        public static LandingFootSettings Settings => LandingFootSettings.Default;

        /// <summary>The sample rig's leg settings (Ankle Height, Air Extension, Max Hip Drop, Max Reach Angle): the rig's defaults.</summary>
        public static LandingLegSettings Legs => LandingLegSettings.Default;

        /// <summary>
        /// The pose with the body centre at <paramref name="centre"/>, <paramref name="timeToLand"/> seconds before the predicted
        /// contact <paramref name="landing"/> (≤ 0 once touching), the pelvis lowered by <paramref name="crouch"/>. With
        /// <paramref name="reach"/> false (a contact too steep for the rig) the weight stays 0: the air pose.
        /// </summary>
        public static LegFrame Pose(ReferenceWorld world, in LandingResult landing, Vector2 gravity, Vector2 centre, float halfHeight,
            float timeToLand, float facing, float crouch, bool reach)
        {
            Vector2 up = gravity.LengthSquared() > 0f ? -Vector2.Normalize(gravity) : Vector2.UnitY;
            var side = new Vector2(up.Y, -up.X); // +X when up is +Y
            var caster = new ReferenceCaster(world, ProbeShape.Point);
            var contact = new LandingContact(landing.Point, landing.Normal, timeToLand, landing.ImpactVelocity, gravity);
            LandingFeet feet = LandingFootPlacement.Place(ref caster, contact, Settings);
            float weight = reach && feet.IsPlaced ? feet.Weight : 0f;
            Vector2 sole = centre - up * halfHeight;
            Vector2 restHips = sole + up * HipAboveSole;
            bool right = facing >= 0f;
            Vector2 spacing = side * (HipSpacing * (right ? 1f : -1f));
            FootTarget frontFoot = right ? feet.Right : feet.Left, backFoot = right ? feet.Left : feet.Right;
            LandingLegSettings legs = Legs;
            Vector2 frontAnkle = LandingLegPose.PlantedAnkle(frontFoot, legs.AnkleHeight);
            Vector2 backAnkle = LandingLegPose.PlantedAnkle(backFoot, legs.AnkleHeight);
            float drop = LandingLegPose.HipDrop(legs, weight,
                LandingLegPose.DropToReach(restHips + spacing, frontAnkle, up, 2f * BoneLength),
                LandingLegPose.DropToReach(restHips - spacing, backAnkle, up, 2f * BoneLength));
            Vector2 hips = restHips - up * (crouch + drop);
            BendDirection bend = LandingLegPose.FacingBend(BendDirection.CounterClockwise, right);
            return new LegFrame
            {
                TimeToLand = timeToLand,
                Weight = weight,
                Sole = sole,
                Up = up,
                Crouch = crouch,
                HipDrop = drop,
                Feet = feet,
                Front = Leg(legs, hips + spacing, frontFoot, frontAnkle, up, weight, bend),
                Back = Leg(legs, hips - spacing, backFoot, backAnkle, up, weight, bend),
            };
        }

        // The air pose hangs straight down from the hip, as the demo character's rest pose (hip to ankle) does.
        static LegPose Leg(in LandingLegSettings legs, Vector2 hip, FootTarget foot, Vector2 ankle, Vector2 up, float weight, BendDirection bend) =>
            new LegPose
            {
                Foot = foot,
                Solution = LandingLegPose.Solve(legs, hip, BoneLength, BoneLength, -up, ankle, foot.Normal, up, weight, bend),
            };
    }
}
