using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// A solved two-bone limb (root → joint → end), returned by <see cref="TwoBoneIk"/>. Every field is always finite.
    /// Angles are radians, counterclockwise positive, measured in the world frame from +X (the <c>atan2(y, x)</c> convention,
    /// which is also Unity's Z rotation of a bone whose rest direction is +X).
    /// </summary>
    public readonly struct TwoBonePose
    {
        /// <summary>The root (hip) position used (world units); the origin when the given root was not finite.</summary>
        public readonly Vector2 Root;

        /// <summary>The joint (knee) position (world units), at upper-bone length from <see cref="Root"/>.</summary>
        public readonly Vector2 Joint;

        /// <summary>The end (foot) position (world units), at lower-bone length from <see cref="Joint"/>; equals the target when <see cref="Status"/> is <see cref="TwoBoneIkStatus.Reached"/>.</summary>
        public readonly Vector2 End;

        /// <summary>World angle of the upper bone, root → joint (radians, in [−π, π]). When the upper bone has zero length it is the angle of the lower bone.</summary>
        public readonly float UpperAngle;

        /// <summary>
        /// Angle of the lower bone relative to the upper bone (radians, in [−π, π]): 0 when straight, ±π when fully folded.
        /// Its sign is opposite to the bend: negative for <see cref="BendDirection.CounterClockwise"/>, positive for <see cref="BendDirection.Clockwise"/>.
        /// </summary>
        public readonly float KneeAngle;

        /// <summary>How the target was treated (reached, clamped, or invalid input and fallback).</summary>
        public readonly TwoBoneIkStatus Status;

        /// <summary>Creates a pose (the solver is the normal source; this exists for tests and callers that blend poses).</summary>
        /// <param name="root">Root position (world units).</param>
        /// <param name="joint">Joint position (world units).</param>
        /// <param name="end">End position (world units).</param>
        /// <param name="upperAngle">World angle of the upper bone (radians).</param>
        /// <param name="kneeAngle">Lower bone angle relative to the upper bone (radians).</param>
        /// <param name="status">How the target was treated.</param>
        public TwoBonePose(Vector2 root, Vector2 joint, Vector2 end, float upperAngle, float kneeAngle, TwoBoneIkStatus status)
        {
            Root = root;
            Joint = joint;
            End = end;
            UpperAngle = upperAngle;
            KneeAngle = kneeAngle;
            Status = status;
        }

        /// <summary>True when the end reached the target (<see cref="Status"/> is <see cref="TwoBoneIkStatus.Reached"/>).</summary>
        public bool Reachable => Status == TwoBoneIkStatus.Reached;

        /// <summary>World angle of the lower bone, joint → end (radians): <see cref="UpperAngle"/> + <see cref="KneeAngle"/>, not wrapped (in [−2π, 2π]).</summary>
        public float LowerAngle => UpperAngle + KneeAngle;
    }
}
