namespace Touchdown
{
    /// <summary>
    /// How two materials' friction or bounciness are combined at a contact: Unity 6's <c>PhysicsMaterialCombine2D</c>
    /// (same names and values). When the two materials ask for different modes, the higher value wins
    /// (Maximum, then Minimum, Multiply, Mean, Average), as Unity documents. Unity 2022.3 has no combine modes: it always
    /// mixes friction as <see cref="Mean"/> and bounciness as <see cref="Maximum"/> (Box2D's own rules), which are the defaults
    /// of <see cref="SurfaceMaterial.Default"/>.
    /// </summary>
    internal enum MaterialCombine
    {
        /// <summary>(a + b) / 2.</summary>
        Average = 0,

        /// <summary>√(a·b), the geometric mean: Box2D's friction mixing and Unity's default for friction.</summary>
        Mean = 1,

        /// <summary>a·b.</summary>
        Multiply = 2,

        /// <summary>min(a, b).</summary>
        Minimum = 3,

        /// <summary>max(a, b): Box2D's restitution mixing and Unity's default for bounciness.</summary>
        Maximum = 4,
    }
}
