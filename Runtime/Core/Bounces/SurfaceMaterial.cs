using System;

namespace Touchdown
{
    /// <summary>
    /// Friction and bounciness of one side of a contact (Unity's <c>PhysicsMaterial2D</c>): the body's material or a
    /// surface's. <see cref="Combine"/> mixes two of them the way Unity's Physics2D does.
    /// </summary>
    [Serializable]
    public struct SurfaceMaterial
    {
        /// <summary>Coulomb friction coefficient (≥ 0; Unity's <c>PhysicsMaterial2D.friction</c>). Default 0.4.</summary>
        public float Friction;

        /// <summary>Restitution (≥ 0; Unity's <c>PhysicsMaterial2D.bounciness</c>): 0 no bounce, 1 a perfect bounce. Default 0.</summary>
        public float Bounciness;

        /// <summary>How friction is mixed with the other side's (Unity 6's <c>frictionCombine</c>). Default: the geometric mean, as Box2D.</summary>
        internal MaterialCombine FrictionCombine;

        /// <summary>How bounciness is mixed with the other side's (Unity 6's <c>bounceCombine</c>). Default: the larger of the two, as Box2D.</summary>
        internal MaterialCombine BounceCombine;

        /// <summary>Unity's default material (no <c>PhysicsMaterial2D</c> assigned): friction 0.4, bounciness 0, Mean / Maximum.</summary>
        public static SurfaceMaterial Default => new SurfaceMaterial(0.4f, 0f);

        /// <summary>Creates a material with the default combine modes (the only ones Unity 2022.3 has).</summary>
        /// <param name="friction">Friction coefficient, ≥ 0.</param>
        /// <param name="bounciness">Restitution, ≥ 0.</param>
        public SurfaceMaterial(float friction, float bounciness)
        {
            Friction = friction;
            Bounciness = bounciness;
            FrictionCombine = MaterialCombine.Mean;
            BounceCombine = MaterialCombine.Maximum;
        }

        /// <summary>True when both coefficients are finite and not negative and both modes are defined.</summary>
        public bool IsValid =>
            FiniteMath.IsFinite(Friction) && Friction >= 0f && FiniteMath.IsFinite(Bounciness) && Bounciness >= 0f
            && FrictionCombine >= MaterialCombine.Average && FrictionCombine <= MaterialCombine.Maximum
            && BounceCombine >= MaterialCombine.Average && BounceCombine <= MaterialCombine.Maximum;

        /// <summary>
        /// The friction and restitution of a contact between <paramref name="a"/> and <paramref name="b"/>. Each quantity uses
        /// the higher-priority mode of the two sides (Maximum, then Minimum, Multiply, Mean, Average, as Unity 6 documents); materials made with the public constructor use Box2D's rules, friction √(a·b) and bounciness max(a, b).
        /// </summary>
        /// <param name="a">One side (the body).</param>
        /// <param name="b">The other side (the surface).</param>
        /// <param name="friction">The mixed friction coefficient.</param>
        /// <param name="restitution">The mixed restitution.</param>
        public static void Combine(in SurfaceMaterial a, in SurfaceMaterial b, out float friction, out float restitution)
        {
            friction = Mix(a.Friction, b.Friction, Stronger(a.FrictionCombine, b.FrictionCombine));
            restitution = Mix(a.Bounciness, b.Bounciness, Stronger(a.BounceCombine, b.BounceCombine));
        }

        static MaterialCombine Stronger(MaterialCombine a, MaterialCombine b) => a > b ? a : b;

        static float Mix(float a, float b, MaterialCombine mode)
        {
            switch (mode)
            {
                case MaterialCombine.Average: return 0.5f * (a + b);
                case MaterialCombine.Multiply: return a * b;
                case MaterialCombine.Minimum: return Math.Min(a, b);
                case MaterialCombine.Maximum: return Math.Max(a, b);
                default: return (float)Math.Sqrt(a * b); // Mean (b2MixFriction)
            }
        }
    }
}
