namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>Which way <see cref="LandingFootPlacement"/> casts to find the ground under each foot.</summary>
    public enum FootProbeAxis
    {
        /// <summary>Along gravity (straight down); along −normal when gravity is zero. Suits steps and ledges.</summary>
        Gravity = 0,

        /// <summary>Along −normal of the landing surface, perpendicular to the tangent line the feet are spread on.</summary>
        SurfaceNormal = 1,
    }
}
