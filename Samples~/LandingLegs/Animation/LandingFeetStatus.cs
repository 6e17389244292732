namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>The outcome of <see cref="LandingFootPlacement.Place"/>.</summary>
    public enum LandingFeetStatus
    {
        /// <summary>Nothing has been placed (the value of <c>default(LandingFeet)</c>).</summary>
        None = 0,

        /// <summary>Both feet were placed; each says whether its probe found a surface (<see cref="FootTarget.HitSurface"/>).</summary>
        Placed = 1,

        /// <summary>
        /// The contact holds a NaN or infinite value, a zero normal or a point beyond <see cref="FootPlacementLimits.MaxCoordinate"/>.
        /// Nothing was cast; both feet sit at the contact point (the origin if it is bad) with rotation 0 and weight 0.
        /// </summary>
        InvalidContact = 2,

        /// <summary>The settings failed <see cref="LandingFootSettings.Validate"/>. Nothing was cast; feet and weight as for <see cref="InvalidContact"/>.</summary>
        InvalidSettings = 3,
    }
}
