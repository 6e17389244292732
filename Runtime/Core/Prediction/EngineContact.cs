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
        /// Separation of a body registered at <paramref name="pose"/> by the collide phase from the contact skin S, measured
        /// along <paramref name="normal"/> (s ≤ 0 within the skin; a discrete body may end a step far deeper than S): one
        /// cast from <paramref name="reach"/> out along the normal back to the pose, with the skin. Where the skin boundary
        /// lies a fraction f along that cast, the pose is S − (1 − f)·reach from the surface, so s = −(1 − f)·reach. Exact
        /// against a flat surface for any probe shape and any surface motion (the cast is at the pose's instant
        /// <paramref name="time"/>); <paramref name="reach"/> must exceed the depth (a cast starting inside gives −reach).
        /// </summary>
        internal static float SkinSeparation<TCaster>(ref TCaster caster, Vector2 pose, Vector2 normal, float skin, float reach,
            float time, ref int casts)
            where TCaster : ISegmentCaster
        {
            if (!(reach > 0f))
                return 0f;
            casts++;
            if (!caster.Cast(new SweepQuery(pose + reach * normal, pose, skin, false, time, time), out CastHit boundary))
                return 0f; // the pose lies outside the skin along this normal (a corner): nothing to push out
            float fraction = boundary.StartedInside ? 0f : boundary.Fraction >= 0f ? Math.Min(boundary.Fraction, 1f) : 0f;
            return -(1f - fraction) * reach;
        }

        /// <summary>
        /// Applies the engine's rule to the exact skin hit of segment <paramref name="k"/> of the block; on success rewrites
        /// <paramref name="hit"/> and <paramref name="hitTime"/> to the registered contact and sets <see cref="SearchBlock.Delay"/> and <see cref="SearchBlock.TimeOfImpact"/>.
        /// Spends at most two casts.
        /// </summary>
        internal static bool Resolve<TCaster>(ref TCaster caster, ref SearchBlock block, int k, ref CastHit hit, ref float hitTime)
            where TCaster : ISegmentCaster
        {
            block.Delay = 0;
            block.TimeOfImpact = false;
            if (hit.StartedInside)
                return true; // already within the skin at sample k: registered there (at the launch: StartedInside)
            if (block.Detection == CollisionDetection.Continuous && TimeOfImpact(ref caster, ref block, k, out CastHit impact, out float impactTime, out _))
            {
                hit = impact;
                hitTime = impactTime;
                return true;
            }
            return NextCollide(ref caster, ref block, k, ref hit, ref hitTime);
        }

        /// <summary>
        /// <see cref="Resolve"/> for a segment where the contact is expected (a conservative hit's plane pointed to it) and
        /// whose start is known to lie outside the skin (every earlier segment was proven clear, and it is not the launch):
        /// continuous mode asks the time-of-impact question first, which settles most contacts in one cast, and casts the
        /// skin only when it finds none. Same answers as the skin cast followed by <see cref="Resolve"/> (a TOI contact is
        /// taken from the TOI cast alone either way); one cast fewer for a TOI contact, one more when the segment is clear.
        /// </summary>
        internal static bool ResolveExpected<TCaster>(ref TCaster caster, ref SearchBlock block, int k, out CastHit hit, out float hitTime)
            where TCaster : ISegmentCaster
        {
            block.Delay = 0;
            block.TimeOfImpact = false;
            if (TimeOfImpact(ref caster, ref block, k, out hit, out hitTime, out _))
                return true;
            // No TOI event (or, not expected, a start within T − tolerance): the skin cast, then Resolve's collide rule.
            double ta = block.StartTime + k * block.Step;
            if (!BlockSearch.CastExact(ref caster, ref block, ta, ta + block.Step, block.Positions[k], block.Positions[k + 1], out hit, out hitTime))
                return false;
            return hit.StartedInside || NextCollide(ref caster, ref block, k, ref hit, ref hitTime);
        }

        /// <summary>
        /// The TOI phase of step k + 1 (continuous mode): one cast of segment <paramref name="k"/> with the probe widened to
        /// T − tolerance. When it hits, the engine stops the body where the separation is T, which lies `tolerance` earlier
        /// along the approach. Along a straight sweep the separation s from a convex surface is a convex function of the
        /// fraction, falling at the rate −d·n at the hit (d the step's motion, n the hit's normal): its tangent there says the
        /// stop lies at most tolerance/(−d·n) of the step before the hit, and its chord from the segment's start, where
        /// s ≥ S, says at least reached·tolerance/(s(0) − T + tolerance), no more than reached·tolerance/(S − T + tolerance).
        /// The smaller of tolerance/(−d·n) and reached·tolerance/(S − T + tolerance) therefore lies between the two bounds
        /// (both equal the truth against a flat surface), and a grazing approach, where −d·n is small, stays within the
        /// segment. d is taken in the surface's
        /// own frame: the segment less the surface's motion over the step (<see cref="CastHit.SurfaceVelocity"/>, zero for
        /// static surfaces). The contact point slides back with the body along the surface and moves back with the surface. A start already within
        /// T − tolerance (a hit inside at fraction 0) is no TOI event of this step. The cast is the step's time-of-impact
        /// question (<see cref="SweepQuery.ImpactTolerance"/>): a caster that follows the engine's solver where the plain sweep
        /// misses, or where another surface stops the body first, reports the solver's stop itself
        /// (<see cref="CastHit.IsTimeOfImpactStop"/>), taken without the back-off.
        /// </summary>
        static bool TimeOfImpact<TCaster>(ref TCaster caster, ref SearchBlock block, int k, out CastHit hit, out float hitTime,
            out bool startedInside)
            where TCaster : ISegmentCaster
        {
            Vector2 a = block.Positions[k];
            Vector2 b = block.Positions[k + 1];
            double ta = block.StartTime + k * block.Step;
            float target = ToiSeparation(block.Skin);
            float tolerance = Math.Min(k_ToiTolerance, target);
            block.Casts++;
            bool reaches = caster.Cast(SweepQuery.TimeOfImpact(a, b, target - tolerance, tolerance, (float)ta, (float)(ta + block.Step)), out CastHit impact);
            // Only a hit at the sweep's start is a start within T − tolerance. A caster that steps its surfaces through the
            // sweep (a rotating mover's frozen-angle pieces, MovingTerrainCaster) can flag a hit inside at a later fraction:
            // the surface reached the probe during the step, a TOI event at that fraction like any other hit.
            startedInside = reaches && impact.StartedInside && !(impact.Fraction > 0f);
            hit = default;
            hitTime = 0f;
            if (!reaches || startedInside)
                return false;

            Vector2 d = b - a;
            Vector2 approach = d - (float)block.Step * impact.SurfaceVelocity; // the step's motion in the surface's own frame
            float reached = impact.Fraction >= 0f ? Math.Min(impact.Fraction, 1f) : 0f;
            float span = block.Skin - target + tolerance; // 0 without a skin: then T = tolerance = 0 and the cast's hit stands
            float fraction = reached;
            if (span > 0f && !impact.IsTimeOfImpactStop) // a caster that followed the engine's solver reports its stop as it is
            {
                float normalLength = impact.Normal.Length();
                float closing = normalLength > 0f ? -Vector2.Dot(approach, impact.Normal) / normalLength : 0f;
                float atMost = reached * (tolerance / span);
                float back = closing > 0f ? Math.Min(tolerance / closing, atMost) : atMost;
                fraction = reached - (back >= 0f ? back : 0f);
            }
            // In the surface's frame the body backs off along the approach and the contact point slides with it, along the
            // surface; the surface itself was (reached − fraction) of a step's motion short of where the cast met it.
            float backOff = fraction - reached;
            Vector2 slide = backOff * approach;
            Vector2 point = impact.Point + slide - Vector2.Dot(slide, impact.Normal) * impact.Normal
                + backOff * (float)block.Step * impact.SurfaceVelocity;
            hit = new CastHit(point, impact.Normal, a + fraction * d, fraction, impact.SurfaceId, false, impact.SurfaceVelocity);
            hitTime = (float)(ta + fraction * block.Step);
            block.TimeOfImpact = true;
            return true;
        }

        /// <summary>No TOI event in segment <paramref name="k"/> (or discrete mode): the collide phase of the next step sees pose k + 1, one cast.</summary>
        static bool NextCollide<TCaster>(ref TCaster caster, ref SearchBlock block, int k, ref CastHit hit, ref float hitTime)
            where TCaster : ISegmentCaster
        {
            if (block.StepBase + k + 2 > block.LastStep)
                return false;
            block.Casts++;
            Vector2 b = block.Positions[k + 1];
            double ta = block.StartTime + k * block.Step;
            float tb = (float)(ta + block.Step); // the pose after step k + 1, where the next collide phase sees the body
            if (!caster.Cast(new SweepQuery(b, b, block.Skin, false, tb, tb), out CastHit pose))
                return false;
            hit = new CastHit(pose.Point, pose.Normal, b, 1f, pose.SurfaceId, false, pose.SurfaceVelocity);
            hitTime = (float)(ta + block.Step);
            block.Delay = 1;
            return true;
        }
    }
}
