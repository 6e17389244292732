using System.Numerics;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Cli
{
    /// <summary>One leg of a <see cref="LegFrame"/>.</summary>
    internal struct LegPose
    {
        /// <summary>The core's foot target on the ground.</summary>
        public FootTarget Foot;

        /// <summary>The core's pose of the leg: ankle target, sole normal and the solved bones.</summary>
        public LandingLegSolution Solution;

        /// <summary>Where the ankle was sent (world units), before the IK's reach limit.</summary>
        public Vector2 Target => Solution.Target;

        /// <summary>The solved leg: hip, knee, ankle.</summary>
        public TwoBonePose Ik => Solution.Ik;

        /// <summary>Unit normal the sole is turned to (up blended into the ground normal by the weight).</summary>
        public Vector2 SoleNormal => Solution.SoleNormal;
    }
}
