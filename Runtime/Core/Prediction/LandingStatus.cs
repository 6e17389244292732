namespace Touchdown
{
    /// <summary>
    /// The outcome of one landing prediction. Every value is reachable and documented in
    /// <c>Documentation~/landing-predictor.md</c>; a per-frame caller only needs to branch on it.
    /// </summary>
    public enum LandingStatus
    {
        /// <summary>No prediction has been made (the value of <c>default(LandingResult)</c>).</summary>
        None = 0,

        /// <summary>The body touches an accepted surface within the searched window; every field of the result is valid.</summary>
        Landed = 1,

        /// <summary>The whole window (max steps / max time) was searched and nothing was hit. Predict again later or treat the body as airborne.</summary>
        NoLanding = 2,

        /// <summary>
        /// The probe already overlaps (or lies within the contact skin of) a surface it is moving into at the start.
        /// The body is effectively grounded now; the result carries that surface's id, point and normal, with time 0.
        /// </summary>
        StartedInside = 3,

        /// <summary>Velocity and effective gravity are both zero and no custom acceleration is given: the body never moves, so it never lands.</summary>
        Stationary = 4,

        /// <summary>The launch state holds a NaN or infinite value, or a position beyond 10⁷ world units or a speed beyond 10⁶ world units per second. Nothing was cast.</summary>
        InvalidLaunch = 5,

        /// <summary>The settings failed <see cref="PredictionSettings.Validate"/> (time step, step limit, offsets ...). Nothing was cast.</summary>
        InvalidSettings = 6,

        /// <summary>The caster cannot sweep the requested probe shape (for example a box probe against a caster that only supports rays and circles). Never a wrong answer.</summary>
        UnsupportedProbe = 7,

        /// <summary>The trajectory left the representable world (a coordinate beyond 10⁷ world units) before anything was hit, or the contact itself lies beyond it.</summary>
        LeftWorld = 8,
    }
}
