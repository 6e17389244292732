using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>One leg posed by <see cref="LandingLegPose.Solve"/>: where the ankle was sent, how the sole is turned, and the solved bones.</summary>
    public readonly struct LandingLegSolution
    {
        /// <summary>Where the ankle was sent (world units): the air pose blended into the planted ankle by the weight, before the IK's reach limit.</summary>
        public readonly Vector2 Target;

        /// <summary>Unit normal the sole is turned to: up blended into the planted ground normal by the weight (up when the blend vanishes). Always finite.</summary>
        public readonly Vector2 SoleNormal;

        /// <summary>The foot's world rotation about Z (radians, counterclockwise positive, in [−π, π]) that turns +Y onto <see cref="SoleNormal"/>.</summary>
        public readonly float FootRotation;

        /// <summary>The solved leg (hip, knee, ankle) from <see cref="TwoBoneIk"/>; its status says whether the target was reached.</summary>
        public readonly TwoBonePose Ik;

        /// <summary>Creates a solution (<see cref="LandingLegPose.Solve"/> is the normal source).</summary>
        /// <param name="target">Ankle target (world units).</param>
        /// <param name="soleNormal">Unit sole normal.</param>
        /// <param name="footRotation">World Z rotation turning +Y onto the sole normal (radians).</param>
        /// <param name="ik">The solved bones.</param>
        public LandingLegSolution(Vector2 target, Vector2 soleNormal, float footRotation, TwoBonePose ik)
        {
            Target = target;
            SoleNormal = soleNormal;
            FootRotation = footRotation;
            Ik = ik;
        }
    }
}
