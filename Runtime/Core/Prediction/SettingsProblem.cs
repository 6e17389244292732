namespace Touchdown
{
    /// <summary>What <see cref="PredictionSettings.Validate"/> found wrong; each names the field and its accepted range.</summary>
    public enum SettingsProblem
    {
        /// <summary>The settings are valid.</summary>
        None = 0,

        /// <summary><see cref="PredictionSettings.Model"/> is not a defined <see cref="MotionModel"/>.</summary>
        UnknownModel,

        /// <summary><see cref="PredictionSettings.FixedDeltaTime"/> is NaN or outside [0.0001, 1].</summary>
        FixedDeltaTime,

        /// <summary><see cref="PredictionSettings.TimeStep"/> is NaN or outside [0.0001, 1].</summary>
        TimeStep,

        /// <summary><see cref="PredictionSettings.MaxSteps"/> is outside [1, 100 000].</summary>
        MaxSteps,

        /// <summary><see cref="PredictionSettings.MaxTime"/> is NaN, not positive, or above 600.</summary>
        MaxTime,

        /// <summary><see cref="PredictionSettings.ContactOffset"/> is NaN, negative or above 1.</summary>
        ContactOffset,

        /// <summary><see cref="PredictionSettings.MaxTranslationSpeed"/> is NaN or below 0.001.</summary>
        MaxTranslationSpeed,

        /// <summary><see cref="PredictionSettings.MaxGroundAngle"/> is NaN or outside [0, 89].</summary>
        MaxGroundAngle,

        /// <summary><see cref="PredictionSettings.RefinementTolerance"/> is NaN or outside [1e-6, 1].</summary>
        RefinementTolerance,

        /// <summary><see cref="PredictionSettings.TerminalSpeed"/> is NaN or negative.</summary>
        TerminalSpeed,

        /// <summary>A rise or fall gravity multiplier is NaN or outside [0, 100].</summary>
        GravityMultiplier,

        /// <summary><see cref="PredictionSettings.CollisionDetection"/> is not a defined <see cref="Touchdown.CollisionDetection"/>.</summary>
        UnknownCollisionDetection,

        /// <summary><see cref="PredictionSettings.MaxContacts"/> is outside [1, 1000].</summary>
        MaxContacts,

        /// <summary><see cref="PredictionSettings.BounceThreshold"/> is NaN, negative or infinite.</summary>
        BounceThreshold,

        /// <summary><see cref="PredictionSettings.BodyMaterial"/> has a NaN, negative or infinite coefficient.</summary>
        BodyMaterial,
    }
}
