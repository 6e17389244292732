namespace Touchdown
{
    /// <summary>What <see cref="PredictionSettings.Validate"/> found wrong; each names the field and its accepted range.</summary>
    public enum SettingsProblem
    {
        /// <summary>The settings are valid.</summary>
        None = 0,

        /// <summary><see cref="PredictionSettings.Model"/> is not a defined <see cref="MotionModel"/>.</summary>
        UnknownModel,

        /// <summary><see cref="PredictionSettings.FixedDeltaTime"/> is NaN or outside [<see cref="PredictionLimits.MinTimeStep"/>, <see cref="PredictionLimits.MaxTimeStep"/>].</summary>
        FixedDeltaTime,

        /// <summary><see cref="PredictionSettings.TimeStep"/> is NaN or outside [<see cref="PredictionLimits.MinTimeStep"/>, <see cref="PredictionLimits.MaxTimeStep"/>].</summary>
        TimeStep,

        /// <summary><see cref="PredictionSettings.MaxSteps"/> is outside [<see cref="PredictionLimits.MinSteps"/>, <see cref="PredictionLimits.MaxSteps"/>].</summary>
        MaxSteps,

        /// <summary><see cref="PredictionSettings.MaxTime"/> is NaN, not positive, or above <see cref="PredictionLimits.MaxPredictionTime"/>.</summary>
        MaxTime,

        /// <summary><see cref="PredictionSettings.ContactOffset"/> is NaN, negative or above <see cref="PredictionLimits.MaxContactOffset"/>.</summary>
        ContactOffset,

        /// <summary><see cref="PredictionSettings.MaxTranslationSpeed"/> is NaN or below <see cref="PredictionLimits.MinTranslationSpeed"/>.</summary>
        MaxTranslationSpeed,

        /// <summary><see cref="PredictionSettings.MaxGroundAngle"/> is NaN or outside [0, <see cref="PredictionLimits.MaxGroundAngle"/>].</summary>
        MaxGroundAngle,

        /// <summary><see cref="PredictionSettings.RefinementTolerance"/> is NaN or outside [<see cref="PredictionLimits.MinRefinementTolerance"/>, <see cref="PredictionLimits.MaxRefinementTolerance"/>].</summary>
        RefinementTolerance,

        /// <summary><see cref="PredictionSettings.TerminalSpeed"/> is NaN or not positive.</summary>
        TerminalSpeed,

        /// <summary>A rise or fall gravity multiplier is NaN or outside [0, <see cref="PredictionLimits.MaxGravityMultiplier"/>].</summary>
        GravityMultiplier,

        /// <summary><see cref="PredictionSettings.CollisionDetection"/> is not a defined <see cref="Touchdown.CollisionDetection"/>.</summary>
        UnknownCollisionDetection,
    }
}
