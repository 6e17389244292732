using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Box2D 2.4's velocity solve for one contact of a body with frozen rotation against an immovable surface
    /// (<c>b2ContactSolver</c>), in closed form.
    /// <para>
    /// With the body's velocity v, the unit normal n (surface → body) and the tangent t = (n.y, −n.x), the approach speed is
    /// vₙ = v·n. Restitution applies only above the threshold: the target normal speed is b = −e·vₙ when vₙ &lt; −threshold,
    /// else 0. Per unit mass the normal impulse is Pₙ = b − vₙ (never negative: a separating contact gets none). The solver
    /// runs friction before the normal constraint in each iteration, so the first iteration has no friction (the normal
    /// impulse starts at 0 for a new contact); the second clamps the friction impulse to ±μ·Pₙ, and later iterations
    /// change nothing, because with frozen rotation the tangent impulse does not alter vₙ. Hence
    /// </para>
    /// <code>
    ///   v' = v + Pₙ·n + clamp(−v·t, −μ·Pₙ, μ·Pₙ)·t
    /// </code>
    /// <para>
    /// A box lying flat has two manifold points, but with frozen rotation Box2D finds their block matrix singular and keeps
    /// one (<c>pointCount = 1</c>), so the same formula holds. For a rotating body the impulses also spin it; this ignores
    /// that (a documented approximation: see <c>Documentation~/how-it-works.md</c>).
    /// </para>
    /// </summary>
    internal static class ContactResponse
    {
        /// <summary>The velocity after the contact solve.</summary>
        /// <param name="velocity">Velocity entering the solve (world units per second): for Box2D, after this step's gravity.</param>
        /// <param name="normal">Unit surface normal pointing toward the body.</param>
        /// <param name="friction">Mixed friction coefficient μ ≥ 0.</param>
        /// <param name="restitution">Mixed restitution e ≥ 0.</param>
        /// <param name="threshold">Approach speed above which restitution applies (Unity's <c>Physics2D.bounceThreshold</c>, 1 m/s by default).</param>
        /// <param name="bounced">True when restitution applied (the body leaves the surface with speed e·|vₙ|).</param>
        /// <returns>The velocity after the contact (world units per second).</returns>
        public static Vector2 Resolve(Vector2 velocity, Vector2 normal, float friction, float restitution, float threshold, out bool bounced)
        {
            float vn = Vector2.Dot(velocity, normal);
            bounced = false;
            if (!(vn < 0f))
                return velocity; // separating (or resting exactly): the clamped normal impulse is 0, and so is friction's bound
            float target = 0f;
            if (vn < -threshold)
            {
                target = -restitution * vn;
                bounced = target > 0f;
            }

            float normalImpulse = target - vn;
            var tangent = new Vector2(normal.Y, -normal.X);
            float maxFriction = friction * normalImpulse;
            float tangentImpulse = Math.Max(-maxFriction, Math.Min(maxFriction, -Vector2.Dot(velocity, tangent)));
            return velocity + normalImpulse * normal + tangentImpulse * tangent;
        }
    }
}
