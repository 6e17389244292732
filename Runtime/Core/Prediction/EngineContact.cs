using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// When Box2D v2.4 (Unity's Physics2D) registers a contact, step by step, in each collision detection mode; derived in
    /// <c>Documentation~/how-it-works.md</c> ("When the engine registers the contact"). A step runs
    /// collide (contacts from the pose the previous step left) → solve (the free move) → TOI (continuous only).
    /// <list type="bullet">
    /// <item><description>The collide phase of step k + 2 registers a body whose pose k + 1 lies within the contact skin S
    /// (<see cref="PredictionSettings.ContactOffset"/>): the manifold has points once the shapes are closer than their radii.</description></item>
    /// <item><description>The TOI phase of step k + 1 (continuous only) registers it during the step's own sweep when
    /// <c>b2TimeOfImpact</c> gets below its target T = max(linearSlop, S − 3·linearSlop) by more than its tolerance
    /// 0.25·linearSlop before the sweep ends (an impact at the very end of the step is left to the next collide phase);
    /// the body is then stopped where the separation is T.</description></item>
    /// </list>
    /// Segment k (samples k → k + 1) was found to come within S by an exact cast; <see cref="Resolve"/> decides which of the
    /// two applies, or neither (the body passed within the skin without the engine seeing it).
    /// </summary>
    internal static class EngineContact
    {
        /// <summary>Box2D's <c>b2_linearSlop</c> (world units), compiled into the engine.</summary>
        internal const float k_LinearSlop = 0.005f;

        /// <summary><c>b2TimeOfImpact</c>'s tolerance around its target separation (world units).</summary>
        internal const float k_ToiTolerance = 0.25f * k_LinearSlop;

        /// <summary>
        /// The separation at which the TOI solver stops: Box2D's target max(linearSlop, totalRadius − 3·linearSlop) for a
        /// body whose skin is the whole of its radius (a point or a box probe); never above the skin itself.
        /// </summary>
        /// <param name="skin">The contact skin S (≥ 0).</param>
        /// <returns>T in [0, S].</returns>
        internal static float ToiSeparation(float skin) => Math.Min(skin, Math.Max(k_LinearSlop, skin - 3f * k_LinearSlop));

        /// <summary>
        /// Applies the engine's rule to the exact skin hit of segment <paramref name="k"/> of the block; on success rewrites
        /// <paramref name="hit"/> and <paramref name="hitTime"/> to the registered contact and sets <see cref="SearchBlock.Delay"/>.
        /// Spends at most two casts.
        /// </summary>
        internal static bool Resolve<TCaster>(ref TCaster caster, ref SearchBlock block, int k, ref CastHit hit, ref float hitTime)
            where TCaster : ISegmentCaster
        {
            block.Delay = 0;
            if (hit.StartedInside)
                return true; // already within the skin at sample k: registered there (at the launch: StartedInside)

            Vector2 a = block.Positions[k];
            Vector2 b = block.Positions[k + 1];
            double ta = block.StartTime + k * block.Step;
            if (block.Detection == CollisionDetection.Continuous)
            {
                float target = ToiSeparation(block.Skin);
                float tolerance = Math.Min(k_ToiTolerance, target);
                block.Casts++;
                if (caster.Cast(new SweepQuery(a, b, target - tolerance, false), out CastHit impact))
                {
                    // The sweep gets within T − tolerance: the TOI phase stops the body where the separation is T, which
                    // lies `tolerance` earlier along the approach (separation lost per unit fraction: −n·d), yet not before
                    // the sweep came within the skin S ≥ T (a grazing approach would otherwise back off without bound).
                    // The contact point slides back with the body, along the surface.
                    Vector2 d = b - a;
                    float reached = impact.Fraction >= 0f ? Math.Min(impact.Fraction, 1f) : 0f;
                    float entry = hit.Fraction >= 0f ? Math.Min(hit.Fraction, reached) : 0f;
                    float approach = -Vector2.Dot(impact.Normal, d);
                    float fraction = approach > 0f ? Math.Max(entry, reached - tolerance / approach) : reached;
                    Vector2 back = (fraction - reached) * d;
                    Vector2 point = impact.Point + back - Vector2.Dot(back, impact.Normal) * impact.Normal;
                    hit = new CastHit(point, impact.Normal, a + fraction * d, fraction, impact.SurfaceId, false);
                    hitTime = (float)(ta + fraction * block.Step);
                    return true;
                }
            }

            // No TOI event in this step (or discrete mode): the collide phase of the next step sees pose k + 1.
            if (block.StepBase + k + 2 > block.LastStep)
                return false;
            block.Casts++;
            if (!caster.Cast(new SweepQuery(b, b, block.Skin, false), out CastHit pose))
                return false;
            hit = new CastHit(pose.Point, pose.Normal, b, 1f, pose.SurfaceId, false);
            hitTime = (float)(ta + block.Step);
            block.Delay = 1;
            return true;
        }
    }
}
