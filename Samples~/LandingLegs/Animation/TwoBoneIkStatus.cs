namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>How <see cref="TwoBoneIk"/> treated its target; carried by <see cref="TwoBonePose.Status"/>.</summary>
    public enum TwoBoneIkStatus
    {
        /// <summary>The target lies within reach (between |L1 − L2| and L1 + L2, up to <see cref="TwoBoneIk.RelativeReachTolerance"/>); the end sits on it.</summary>
        Reached = 0,

        /// <summary>The target is farther than L1 + L2: the limb is fully extended toward it and the end stops short.</summary>
        TooFar = 1,

        /// <summary>The target is closer than |L1 − L2|: the limb is fully folded and the end lies beyond the target on the same ray.</summary>
        TooClose = 2,

        /// <summary>
        /// An input was NaN, infinite, a negative length, or beyond <see cref="TwoBoneIk.MaxMagnitude"/>: the pose is the documented
        /// fallback (a straight limb from the root, or from the origin when the root itself is bad, along the fallback direction).
        /// </summary>
        InvalidInput = 3,
    }
}
