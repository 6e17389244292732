namespace Touchdown
{
    /// <summary>Which flight a <see cref="LandingArcRenderer"/> shows.</summary>
    internal enum ArcSource
    {
        /// <summary>The body's present flight: from the Rigidbody2D's position and velocity now. Nothing is shown without a non-static Rigidbody2D. The default.</summary>
        CurrentMotion = 0,

        /// <summary>
        /// A launch that has not happened: from the body's position (the transform's without a Rigidbody2D) with
        /// <see cref="LandingArcRenderer.LaunchVelocity"/>, which your aiming code sets each frame (a jump preview).
        /// </summary>
        AimedLaunch = 1,
    }
}
