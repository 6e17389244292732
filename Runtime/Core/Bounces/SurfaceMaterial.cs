using System;

namespace Touchdown
{
    /// <summary>
    /// Friction and bounciness of one side of a contact (Unity's <c>PhysicsMaterial2D</c>): the body's material or a
    /// surface's. <see cref="Combine"/> mixes two of them as Box2D does (Unity 2022.3's only rule, and Unity 6's default).
    /// <c>default(SurfaceMaterial)</c> is friction 0 and bounciness 0, mixed by the same rule.
    /// </summary>
    [Serializable]
    public struct SurfaceMaterial
    {
        /// <summary>Coulomb friction coefficient (≥ 0; Unity's <c>PhysicsMaterial2D.friction</c>). Default 0.4.</summary>
        public float Friction;

        /// <summary>Restitution (≥ 0; Unity's <c>PhysicsMaterial2D.bounciness</c>): 0 no bounce, 1 a perfect bounce. Default 0.</summary>
        public float Bounciness;

        /// <summary>Unity's default material (no <c>PhysicsMaterial2D</c> assigned): friction 0.4, bounciness 0.</summary>
        public static SurfaceMaterial Default => new SurfaceMaterial(0.4f, 0f);

        /// <summary>Creates a material.</summary>
        /// <param name="friction">Friction coefficient, ≥ 0.</param>
        /// <param name="bounciness">Restitution, ≥ 0.</param>
        public SurfaceMaterial(float friction, float bounciness)
        {
            Friction = friction;
            Bounciness = bounciness;
        }

        /// <summary>True when both coefficients are finite and not negative.</summary>
        public bool IsValid =>
            FiniteMath.IsFinite(Friction) && Friction >= 0f && FiniteMath.IsFinite(Bounciness) && Bounciness >= 0f;

        /// <summary>
        /// The friction and restitution of a contact between <paramref name="a"/> and <paramref name="b"/>, as Box2D mixes
        /// them (<c>b2MixFriction</c>, <c>b2MixRestitution</c>): friction √(a·b), restitution max(a, b). Unity 6's combine
        /// modes (<c>PhysicsMaterial2D.frictionCombine</c>, <c>bounceCombine</c>) are not read; their defaults are these rules.
        /// </summary>
        /// <param name="a">One side (the body).</param>
        /// <param name="b">The other side (the surface).</param>
        /// <param name="friction">The mixed friction coefficient.</param>
        /// <param name="restitution">The mixed restitution.</param>
        public static void Combine(in SurfaceMaterial a, in SurfaceMaterial b, out float friction, out float restitution)
        {
            friction = (float)Math.Sqrt(a.Friction * b.Friction);
            restitution = Math.Max(a.Bounciness, b.Bounciness);
        }
    }
}
