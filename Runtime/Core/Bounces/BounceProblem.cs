namespace Touchdown
{
    /// <summary>What <see cref="BounceSettings.Validate"/> found wrong.</summary>
    internal enum BounceProblem
    {
        /// <summary>The settings are valid.</summary>
        None = 0,

        /// <summary><see cref="BounceSettings.MaxContacts"/> is outside [1, <see cref="BounceSettings.MaxContactsLimit"/>].</summary>
        MaxContacts = 1,

        /// <summary><see cref="BounceSettings.BounceThreshold"/> is NaN, negative or infinite.</summary>
        BounceThreshold = 2,

        /// <summary><see cref="BounceSettings.BodyMaterial"/> has a NaN, negative or infinite coefficient or an undefined combine mode.</summary>
        BodyMaterial = 3,
    }
}
