namespace Touchdown.Display
{
    /// <summary>Maps a prediction's status and surface to the <see cref="ArcOutcome"/> that picks its colour.</summary>
    internal static class ArcOutcomes
    {
        /// <summary>
        /// The outcome of a result. A contact (<see cref="LandingStatus.Landed"/> or <see cref="LandingStatus.StartedInside"/>) is
        /// coloured by its surface (a contact that reports no surface counts as ground); a search that found nothing, a body that
        /// never moves and a path that left the world are <see cref="ArcOutcome.NoLanding"/>; a prediction that could not run is
        /// <see cref="ArcOutcome.Invalid"/>; <see cref="LandingStatus.None"/> is <see cref="ArcOutcome.None"/>. Undefined values are invalid.
        /// </summary>
        /// <param name="status">The prediction's status.</param>
        /// <param name="surface">The surface kind of the contact (ignored without one).</param>
        /// <returns>The outcome.</returns>
        public static ArcOutcome From(LandingStatus status, SurfaceKind surface)
        {
            switch (status)
            {
                case LandingStatus.None:
                    return ArcOutcome.None;
                case LandingStatus.Landed:
                case LandingStatus.StartedInside:
                    return surface == SurfaceKind.Wall ? ArcOutcome.Wall
                        : surface == SurfaceKind.Ceiling ? ArcOutcome.Ceiling
                        : ArcOutcome.Ground;
                case LandingStatus.NoLanding:
                case LandingStatus.Stationary:
                case LandingStatus.LeftWorld:
                    return ArcOutcome.NoLanding;
                default:
                    return ArcOutcome.Invalid;
            }
        }

        /// <summary>True for the outcomes that end at a contact (ground, wall, ceiling), which get a landing marker.</summary>
        /// <param name="outcome">Any outcome.</param>
        /// <returns>Whether a marker belongs at the end of the arc.</returns>
        public static bool HasContact(ArcOutcome outcome) =>
            outcome == ArcOutcome.Ground || outcome == ArcOutcome.Wall || outcome == ArcOutcome.Ceiling;
    }
}
