namespace Touchdown
{
    /// <summary>
    /// How far a contact sequence goes and the body's side of each contact. Start from <see cref="Default"/>; an invalid
    /// value makes <see cref="BounceSolver"/> return <see cref="BounceStatus.InvalidSettings"/> instead of throwing.
    /// </summary>
    internal struct BounceSettings
    {
        /// <summary>Largest <see cref="MaxContacts"/> accepted.</summary>
        public const int MaxContactsLimit = 1000;

        /// <summary>Contacts a bounce prediction finds by default.</summary>
        public const int DefaultMaxContacts = 3;

        /// <summary>Unity's default <c>Physics2D.bounceThreshold</c> (m/s).</summary>
        public const float DefaultBounceThreshold = 1f;

        /// <summary>Contacts to find before stopping, in [1, <see cref="MaxContactsLimit"/>]. Default 3.</summary>
        public int MaxContacts;

        /// <summary>
        /// Approach speed (world units per second, ≥ 0) a contact must exceed for restitution to apply; slower contacts stop
        /// the body on the surface. Unity's <c>Physics2D.bounceThreshold</c>; default 1.
        /// </summary>
        public float BounceThreshold;

        /// <summary>The body's material (its collider's or its Rigidbody2D's <c>sharedMaterial</c>). Default <see cref="SurfaceMaterial.Default"/>.</summary>
        public SurfaceMaterial BodyMaterial;

        /// <summary>Three contacts, Unity's bounce threshold and default material.</summary>
        public static BounceSettings Default => new BounceSettings
        {
            MaxContacts = DefaultMaxContacts,
            BounceThreshold = DefaultBounceThreshold,
            BodyMaterial = SurfaceMaterial.Default,
        };

        /// <summary>The bounce fields of <paramref name="settings"/>.</summary>
        /// <param name="settings">Prediction settings carrying the bounce fields.</param>
        /// <returns>The bounce settings.</returns>
        public static BounceSettings From(in PredictionSettings settings) => new BounceSettings
        {
            MaxContacts = settings.MaxContacts,
            BounceThreshold = settings.BounceThreshold,
            BodyMaterial = settings.BodyMaterial,
        };

        /// <summary>Checks every field.</summary>
        /// <returns>The first problem found, or <see cref="BounceProblem.None"/>.</returns>
        public BounceProblem Validate()
        {
            if (MaxContacts < 1 || MaxContacts > MaxContactsLimit)
                return BounceProblem.MaxContacts;
            if (!FiniteMath.IsFinite(BounceThreshold) || BounceThreshold < 0f)
                return BounceProblem.BounceThreshold;
            if (!BodyMaterial.IsValid)
                return BounceProblem.BodyMaterial;
            return BounceProblem.None;
        }
    }
}
