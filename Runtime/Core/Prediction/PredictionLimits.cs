namespace Touchdown
{
    /// <summary>
    /// Every limit the predictor enforces, in one place. The Unity inspector's <c>[Min]</c>/<c>[Range]</c> attributes
    /// and <see cref="PredictionSettings.Validate"/> both use these, so the two can never disagree.
    /// </summary>
    internal static class PredictionLimits
    {
        /// <summary>Smallest time step accepted (seconds).</summary>
        public const float MinTimeStep = 1e-4f;

        /// <summary>Largest time step accepted (seconds).</summary>
        public const float MaxTimeStep = 1f;

        /// <summary>Smallest step limit accepted.</summary>
        public const int MinSteps = 1;

        /// <summary>Largest step limit accepted: a prediction never walks more than this many steps.</summary>
        public const int MaxSteps = 100_000;

        /// <summary>Longest flight searched (seconds); <see cref="PredictionSettings.MaxTime"/> must lie in (0, this].</summary>
        public const float MaxPredictionTime = 600f;

        /// <summary>Largest contact offset (skin) accepted (world units).</summary>
        public const float MaxContactOffset = 1f;

        /// <summary>Smallest per-step translation speed cap accepted (world units per second).</summary>
        public const float MinTranslationSpeed = 1e-3f;

        /// <summary>Largest maximum ground angle accepted (degrees). Ground and ceiling bands must not overlap.</summary>
        public const float MaxGroundAngle = 89f;

        /// <summary>Smallest refinement tolerance accepted (world units).</summary>
        public const float MinRefinementTolerance = 1e-6f;

        /// <summary>Largest refinement tolerance accepted (world units).</summary>
        public const float MaxRefinementTolerance = 1f;

        /// <summary>Largest rise/fall gravity multiplier accepted.</summary>
        public const float MaxGravityMultiplier = 100f;

        /// <summary>
        /// Largest coordinate magnitude (world units) a launch or a path point may have. A generous bound that keeps every
        /// product finite; precision is another matter: a float at coordinate x resolves about x·6e-8 (1 mm at 16 000 units).
        /// </summary>
        public const float MaxCoordinate = 1e7f;

        /// <summary>Largest launch speed component accepted (world units per second).</summary>
        public const float MaxSpeed = 1e6f;

        /// <summary>Largest effective gravity component accepted (world units per second²).</summary>
        public const float MaxAcceleration = 1e6f;

        /// <summary>Largest linear damping accepted (per second).</summary>
        public const float MaxLinearDamping = 1e6f;

        /// <summary>How many times the analytic model may halve a hit segment while refining it.</summary>
        public const int MaxRefinementDepth = 24;

        /// <summary>Casts the analytic model may spend refining hit segments in one prediction, beyond one per segment.</summary>
        public const int MaxRefinementCasts = 64;

        /// <summary>
        /// The most casts one prediction can issue for a given number of steps: block casting is a binary search over at
        /// most two casts per step, the fixed-step model spends at most two more per step deciding whether and when the engine
        /// registers a hit (see <c>Documentation~/how-it-works.md</c>), and refinement spends at most
        /// <see cref="MaxRefinementCasts"/> more. Bounded work: no prediction hangs.
        /// </summary>
        /// <param name="steps">The effective step limit of the prediction (≤ <see cref="MaxSteps"/>).</param>
        /// <returns>An upper bound on <see cref="LandingResult.CastCount"/>.</returns>
        public static int MaxCasts(int steps) => 4 * steps + MaxRefinementCasts;
    }
}
