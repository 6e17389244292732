namespace Touchdown
{
    /// <summary>What is swept along the predicted path: by the Unity component (<c>LandingPredictor.CastShape</c>), and by a <see cref="ProbeShape"/> of the reference caster (<see cref="Ray"/> as a point, circle, box or capsule).</summary>
    public enum CastShape
    {
        /// <summary>A ray from a point offset from the body (a foot). Predicts where that point meets a surface.</summary>
        Ray = 0,

        /// <summary>A circle of a given radius (world units), centred at the probe offset.</summary>
        Circle = 1,

        /// <summary>A capsule of a given size and direction, rotated with the body.</summary>
        Capsule = 2,

        /// <summary>A box of a given size, rotated with the body.</summary>
        Box = 3,

        /// <summary>
        /// The body's own CircleCollider2D, CapsuleCollider2D and BoxCollider2D components, each cast as the equivalent primitive
        /// from its predicted pose; the earliest contact wins. The choice that matches what Unity physics will report. The default.
        /// </summary>
        AttachedColliders = 4,
    }
}
