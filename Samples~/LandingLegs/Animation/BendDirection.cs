namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// Which way a two-bone limb bends, seen from the root looking at the target. The underlying values are the
    /// sign used by <see cref="TwoBoneIk"/> (+1 / −1), so <c>(int)bend</c> can multiply an angle.
    /// </summary>
    public enum BendDirection
    {
        /// <summary>
        /// The upper bone is turned counterclockwise from the root→target line, so the knee lies on its left:
        /// cross(target − root, knee − root) &gt; 0. For a leg hanging down (−Y) with +Y up this puts the knee toward +X.
        /// </summary>
        CounterClockwise = 1,

        /// <summary>
        /// The upper bone is turned clockwise from the root→target line, so the knee lies on its right:
        /// cross(target − root, knee − root) &lt; 0. For a leg hanging down (−Y) this puts the knee toward −X.
        /// </summary>
        Clockwise = -1,
    }
}
