using System.Numerics;
using Touchdown.Samples.LandingLegs.Animation;

namespace Touchdown.Cli
{
    /// <summary>One drawn moment of the sample rig: where the body is, how far the legs reach, and both legs' poses.</summary>
    internal sealed class LegFrame
    {
        /// <summary>Seconds until touchdown (0 at touchdown and after it).</summary>
        public float TimeToLand;

        /// <summary>IK weight in [0, 1] (air pose 0, planted feet 1).</summary>
        public float Weight;

        /// <summary>The body's lowest point (world units): the centre less half its height along up.</summary>
        public Vector2 Sole;

        /// <summary>The scenario body's centre at this moment (world units); the figure is drawn beside it, touching where it touches.</summary>
        public Vector2 BodyCentre;

        /// <summary>Unit up (−gravity).</summary>
        public Vector2 Up;

        /// <summary>How far the crouch lowers the pelvis (world units).</summary>
        public float Crouch;

        /// <summary>How far the pelvis drops so the lower planted foot is reached (world units), on top of the crouch.</summary>
        public float HipDrop;

        /// <summary>Crouch + hip drop: how far the torso and hips sit below their standing height.</summary>
        public float Lowering => Crouch + HipDrop;

        /// <summary>The core's placement for this moment.</summary>
        public LandingFeet Feet;

        public LegPose Front;
        public LegPose Back;
    }
}
