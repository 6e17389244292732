using System;

namespace Touchdown
{
    /// <summary>
    /// How a prediction searches: which motion model, how finely, how far, the controller-side gravity tweaks, and how far a
    /// bounce prediction follows the contacts. The one source of every default: start from <see cref="Default"/>, change what
    /// you need, and call <see cref="Validate"/> where the values are edited (the Unity component does it in <c>OnValidate</c>);
    /// a prediction with invalid settings returns <see cref="LandingStatus.InvalidSettings"/> instead of throwing.
    /// Serializable, so a component can keep one in its inspector.
    /// </summary>
    [Serializable]
    public struct PredictionSettings
    {
        /// <summary>How the path is generated. Default <see cref="MotionModel.FixedStep"/> (matches Unity physics).</summary>
        public MotionModel Model;

        /// <summary>Collision detection mode the fixed-step model predicts (Unity's <c>Rigidbody2D.collisionDetectionMode</c>). Default <see cref="CollisionDetection.Continuous"/>.</summary>
        public CollisionDetection CollisionDetection;

        /// <summary>Physics step h used by <see cref="MotionModel.FixedStep"/> (seconds, [0.0001, 1]; Unity's <c>Time.fixedDeltaTime</c>). Default 0.02.</summary>
        public float FixedDeltaTime;

        /// <summary>Sampling step Δt of <see cref="MotionModel.Analytic"/> and <see cref="MotionModel.Paper"/> (seconds, [0.0001, 1]). Default 0.02.</summary>
        public float TimeStep;

        /// <summary>Most steps searched, in [1, 100 000]. Default 500.</summary>
        public int MaxSteps;

        /// <summary>Longest flight searched (seconds), in (0, 600]. The search stops at whichever of this and <see cref="MaxSteps"/> comes first. Default 10.</summary>
        public float MaxTime;

        /// <summary>
        /// Contact skin of the fixed-step model (world units, [0, 1]; Unity's <c>Physics2D.defaultContactOffset</c>, 0.01 by default):
        /// the distance beyond the shapes at which the engine's contacts begin, the sum of both shapes' skins (Box2D: 0.01 per
        /// polygon or edge). With it the model places the engine's time-of-impact stop, max(0.005, skin − 0.015)
        /// (Documentation~/how-it-works.md).
        /// Not applied by the analytic and paper models, which predict the geometric touch.
        /// </summary>
        public float ContactOffset;

        /// <summary>Per-step speed cap of the fixed-step model (world units per second, ≥ 0.001; <c>Physics2D.maxTranslationSpeed</c>). Default 100.</summary>
        public float MaxTranslationSpeed;

        /// <summary>Steepest surface still classed as <see cref="SurfaceKind.Ground"/> (degrees from up, [0, 89]). Default 45.</summary>
        public float MaxGroundAngle;

        /// <summary>How close the analytic model's landing point must be to the true curve's (world units, measured along the surface, [1e-6, 1]). Default 1e-4 (0.1 mm).</summary>
        public float RefinementTolerance;

        /// <summary>Largest speed along gravity while falling (world units per second); 0 (the default) or <see cref="float.PositiveInfinity"/> for none, like a plain Rigidbody2D.</summary>
        public float TerminalSpeed;

        /// <summary>Gravity multiplier while moving against gravity (rising), in [0, 100]. Default 1.</summary>
        public float RiseGravityMultiplier;

        /// <summary>Gravity multiplier while moving with gravity or at rest along it (falling), in [0, 100]. Default 1.</summary>
        public float FallGravityMultiplier;

        /// <summary>Bounce predictions only (<c>LandingSolver.PredictBounces</c>; a single prediction ignores it): contacts to find before stopping, in [1, 1000]. Default 3.</summary>
        public int MaxContacts;

        /// <summary>
        /// Bounce predictions only: approach speed (world units per second, ≥ 0) a contact must exceed for restitution to apply;
        /// slower contacts stop the body on the surface. Unity's <c>Physics2D.bounceThreshold</c>; default 1.
        /// </summary>
        public float BounceThreshold;

        /// <summary>Bounce predictions only: the body's material (its collider's or its Rigidbody2D's <c>sharedMaterial</c>). Default <see cref="SurfaceMaterial.Default"/>.</summary>
        public SurfaceMaterial BodyMaterial;

        /// <summary>Defaults that reproduce a plain Rigidbody2D in a default Unity project.</summary>
        public static PredictionSettings Default => new PredictionSettings
        {
            Model = MotionModel.FixedStep,
            CollisionDetection = CollisionDetection.Continuous,
            FixedDeltaTime = 0.02f,
            TimeStep = 0.02f,
            MaxSteps = 500,
            MaxTime = 10f,
            ContactOffset = 0.01f,
            MaxTranslationSpeed = 100f,
            MaxGroundAngle = 45f,
            RefinementTolerance = 1e-4f,
            TerminalSpeed = 0f,
            RiseGravityMultiplier = 1f,
            FallGravityMultiplier = 1f,
            MaxContacts = BounceSettings.DefaultMaxContacts,
            BounceThreshold = BounceSettings.DefaultBounceThreshold,
            BodyMaterial = SurfaceMaterial.Default,
        };

        /// <summary>The step used by the selected model (seconds): <see cref="FixedDeltaTime"/> or <see cref="TimeStep"/>.</summary>
        public float ActiveStep => Model == MotionModel.FixedStep ? FixedDeltaTime : TimeStep;

        /// <summary>
        /// Number of steps actually searched: the smaller of <see cref="MaxSteps"/> and ⌈<see cref="MaxTime"/> / step⌉.
        /// Only meaningful for valid settings.
        /// </summary>
        public int EffectiveSteps
        {
            get
            {
                double byTime = System.Math.Ceiling(MaxTime / (double)ActiveStep - 1e-9);
                return (int)System.Math.Max(1.0, System.Math.Min(MaxSteps, byTime));
            }
        }

        /// <summary>True when the settings describe plain gravity (no terminal speed, both multipliers 1), the case with a closed form.</summary>
        public bool IsPlainGravity =>
            !HasTerminalSpeed && RiseGravityMultiplier == 1f && FallGravityMultiplier == 1f;

        /// <summary>True when <see cref="TerminalSpeed"/> caps the fall (finite and positive); 0 and +∞ mean no cap.</summary>
        internal bool HasTerminalSpeed => TerminalSpeed > 0f && !float.IsPositiveInfinity(TerminalSpeed);

        /// <summary>
        /// Checks every field against the range its documentation gives, the bounce fields last. <c>LandingSolver.Predict</c>
        /// and <c>PlanJump</c> check all but the bounce fields, which only bounce predictions use.
        /// </summary>
        /// <returns>The first problem found, or <see cref="SettingsProblem.None"/>.</returns>
        public SettingsProblem Validate()
        {
            SettingsProblem motion = ValidateMotion();
            if (motion != SettingsProblem.None)
                return motion;
            switch (BounceSettings.From(this).Validate())
            {
                case BounceProblem.MaxContacts: return SettingsProblem.MaxContacts;
                case BounceProblem.BounceThreshold: return SettingsProblem.BounceThreshold;
                case BounceProblem.BodyMaterial: return SettingsProblem.BodyMaterial;
                default: return SettingsProblem.None;
            }
        }

        /// <summary>Checks every field a single prediction uses (all but the bounce fields).</summary>
        /// <returns>The first problem found, or <see cref="SettingsProblem.None"/>.</returns>
        internal SettingsProblem ValidateMotion()
        {
            if (Model != MotionModel.FixedStep && Model != MotionModel.Analytic && Model != MotionModel.Paper)
                return SettingsProblem.UnknownModel;
            if (CollisionDetection != CollisionDetection.Continuous && CollisionDetection != CollisionDetection.Discrete)
                return SettingsProblem.UnknownCollisionDetection;
            if (!InRange(FixedDeltaTime, PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep))
                return SettingsProblem.FixedDeltaTime;
            if (!InRange(TimeStep, PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep))
                return SettingsProblem.TimeStep;
            if (MaxSteps < PredictionLimits.MinSteps || MaxSteps > PredictionLimits.MaxSteps)
                return SettingsProblem.MaxSteps;
            if (!InRange(MaxTime, 0f, PredictionLimits.MaxPredictionTime) || MaxTime == 0f)
                return SettingsProblem.MaxTime;
            if (!InRange(ContactOffset, 0f, PredictionLimits.MaxContactOffset))
                return SettingsProblem.ContactOffset;
            if (float.IsNaN(MaxTranslationSpeed) || MaxTranslationSpeed < PredictionLimits.MinTranslationSpeed)
                return SettingsProblem.MaxTranslationSpeed;
            if (!InRange(MaxGroundAngle, 0f, PredictionLimits.MaxGroundAngle))
                return SettingsProblem.MaxGroundAngle;
            if (!InRange(RefinementTolerance, PredictionLimits.MinRefinementTolerance, PredictionLimits.MaxRefinementTolerance))
                return SettingsProblem.RefinementTolerance;
            if (float.IsNaN(TerminalSpeed) || TerminalSpeed < 0f)
                return SettingsProblem.TerminalSpeed;
            if (!InRange(RiseGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier)
                || !InRange(FallGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier))
                return SettingsProblem.GravityMultiplier;
            return SettingsProblem.None;
        }

        static bool InRange(float value, float min, float max) => value >= min && value <= max; // false for NaN
    }
}
