namespace Touchdown.Display
{
    /// <summary>How a predicted arc is shown: what its colour says. Derived from a result by <see cref="ArcOutcomes.From"/>.</summary>
    internal enum ArcOutcome
    {
        /// <summary>Nothing to show (no prediction yet).</summary>
        None = 0,

        /// <summary>Lands on walkable ground (<see cref="SurfaceKind.Ground"/>), or already stands on it.</summary>
        Ground = 1,

        /// <summary>Hits a wall first (<see cref="SurfaceKind.Wall"/>).</summary>
        Wall = 2,

        /// <summary>Hits a ceiling first (<see cref="SurfaceKind.Ceiling"/>).</summary>
        Ceiling = 3,

        /// <summary>No landing within the searched window (also a body that never moves or leaves the world): the arc is drawn to its end, faded.</summary>
        NoLanding = 4,

        /// <summary>The prediction could not run (invalid launch or settings, unsupported probe): no arc, only the label.</summary>
        Invalid = 5,
    }
}
