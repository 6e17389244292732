using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// One block of consecutive path samples to search for the first contact, plus the counters the search spends.
    /// Samples are <see cref="Positions"/>[0..n]; sample k sits at time <see cref="StartTime"/> + k·<see cref="Step"/>.
    /// </summary>
    internal ref struct SearchBlock
    {
        public ReadOnlySpan<Vector2> Positions;
        public double StartTime;
        public double Step;

        /// <summary>Skin added to every exact cast (the fixed-step contact offset; 0 otherwise).</summary>
        public float Skin;

        /// <summary>Analytic model: the samples lie on <see cref="Curve"/>, which bends away from the chords.</summary>
        public bool OnCurve;

        /// <summary>Refine hit segments against <see cref="Curve"/> (analytic); false casts chords exactly once (paper, fixed-step).</summary>
        public bool Refine;

        public AnalyticTrajectory Curve;
        public float Tolerance;

        /// <summary>Fixed-step model: a segment's exact hit becomes a contact only by the engine's rules (<see cref="EngineContact"/>).</summary>
        public bool EngineRule;

        /// <summary>The collision detection mode <see cref="EngineContact"/> follows.</summary>
        public CollisionDetection Detection;

        /// <summary>Steps simulated before this block (its sample 0 is the pose after them).</summary>
        public int StepBase;

        /// <summary>The last step the search may report (the window, <see cref="PredictionSettings.EffectiveSteps"/>).</summary>
        public int LastStep;

        /// <summary>Set by <see cref="EngineContact"/>: 1 when the contact of segment k registers in step k + 2 (at pose k + 1), else 0.</summary>
        public int Delay;

        /// <summary>Set by <see cref="EngineContact"/>: true when the time-of-impact phase of step k + 1 registers the contact.</summary>
        public bool TimeOfImpact;

        public int Casts;
        public int RefinementBudget;

        /// <summary><paramref name="setup"/> over the samples <paramref name="positions"/>.</summary>
        public static SearchBlock Over(in SearchBlock setup, ReadOnlySpan<Vector2> positions)
        {
            SearchBlock block = setup;
            block.Positions = positions;
            return block;
        }
    }

    /// <summary>
    /// Finds the earliest exact contact along a block of path segments while casting as little as possible.
    /// <para>
    /// A chord from sample lo to sample hi is cast <i>conservatively</i>, inflated by the largest distance of the true path
    /// between them from the chord (measured from the samples for the fixed-step polyline; the bound |a|·T²/8 for a curve
    /// with acceleration at most |a| over time T). Everything the path can touch lies inside that inflated sweep, so a miss
    /// clears all segments at once; a hit splits the span in halves, earlier half first, down to single segments that are
    /// cast exactly. Results are identical to casting every segment; the cost is one cast for a clear span and about
    /// one per halving to locate a contact.
    /// </para>
    /// </summary>
    internal static class BlockSearch
    {
        /// <summary>Relative and absolute safety margin on conservative inflations, against float rounding.</summary>
        const float k_InflationMargin = 1e-4f;
        const float k_InflationFloor = 1e-6f;

        /// <summary>Chord parameter kept back from a conservative hit's fraction before skipping, against float rounding.</summary>
        const float k_SkipMargin = 1e-4f;

        /// <summary>
        /// Finds the earliest exact contact on segments lo..hi−1. <c>probe</c> false skips this span's own conservative
        /// cast and goes straight to its halves: used for a later half whose earlier sibling came back clear, where the
        /// parent's hit most likely lies, so its cast would only repeat the parent's answer. Skipping a test never
        /// changes the result, only which casts are spent.
        /// </summary>
        public static bool FirstHit<TCaster>(ref TCaster caster, ref SearchBlock block, int lo, int hi, bool probe,
            out int segment, out CastHit hit, out float hitTime)
            where TCaster : ISegmentCaster
        {
            if (hi - lo == 1)
            {
                segment = lo;
                // A hit the engine would not register (a fixed-step body passing within the skin without touching, or
                // through thin geometry in discrete mode) counts as a miss: the search goes on with the next segment.
                return CastSegment(ref caster, ref block, lo, out hit, out hitTime)
                    && (!block.EngineRule || EngineContact.Resolve(ref caster, ref block, lo, ref hit, ref hitTime));
            }

            if (probe)
            {
                float inflation = block.Skin + Widen(block.OnCurve
                    ? CurveBound(block.Curve.MaxAcceleration, (hi - lo) * block.Step)
                    : MaxDeviation(block.Positions, lo, hi));
                block.Casts++;
                if (!caster.Cast(new SweepQuery(block.Positions[lo], block.Positions[hi], inflation, true,
                    (float)(block.StartTime + lo * block.Step), (float)(block.StartTime + hi * block.Step)), out CastHit reach))
                {
                    segment = -1;
                    hit = default;
                    hitTime = 0f;
                    return false;
                }

                // Nothing lies within the inflated sweep before the chord parameter the conservative hit reports, so every
                // segment wholly covered by chord parameters below it is clear: resume at the first one that may touch.
                int first = FirstReachable(ref block, lo, hi, reach.Fraction);
                if (first > lo)
                    return FirstHit(ref caster, ref block, first, hi, false, out segment, out hit, out hitTime);
            }

            int mid = (lo + hi) >> 1;
            return FirstHit(ref caster, ref block, lo, mid, true, out segment, out hit, out hitTime)
                || FirstHit(ref caster, ref block, mid, hi, false, out segment, out hit, out hitTime);
        }

        /// <summary>
        /// The first segment of lo..hi−1 that the inflated chord sweep may touch, given that it touches nothing below chord
        /// parameter <paramref name="fraction"/>. Each path point lies within the inflation of a chord point: for a curve, the
        /// chord point of the same time (parameter k/n for sample k, in between for the curve between samples); for a
        /// polyline, its closest chord point, whose parameter varies monotonically along each segment. A segment whose end
        /// parameters are both below the fraction is covered by clear sweep and skipped. A fraction of 0, NaN, or a caster
        /// that reports a later fraction than the true first contact would break this: <see cref="SweepQuery"/> requires a
        /// conservative hit's fraction to be at most the first contact's.
        /// </summary>
        static int FirstReachable(ref SearchBlock block, int lo, int hi, float fraction)
        {
            if (!(fraction > k_SkipMargin))
                return lo;
            float below = fraction - k_SkipMargin;
            ReadOnlySpan<Vector2> points = block.Positions;
            if (block.OnCurve)
            {
                // Sample j + 1 sits at chord parameter (j + 1 − lo)/n: the first segment whose end is not below the
                // fraction is the one holding parameter `below`.
                int n = hi - lo;
                for (int j = lo; j < hi; j++)
                {
                    if (!((float)(j + 1 - lo) / n < below))
                        return j;
                }
                return hi - 1;
            }

            Vector2 a = points[lo];
            Vector2 ab = points[hi] - a;
            float lengthSquared = ab.LengthSquared();
            if (!(lengthSquared > 0f))
                return lo; // a polyline that returns to its start: every point's closest chord point is the start itself
            // Parameter of a point p: (p − a)·ab / |ab|²; compared as (p − a)·ab < below·|ab|² to spare a division per sample.
            float limit = below * lengthSquared;
            for (int j = lo; j < hi; j++)
            {
                if (!(Vector2.Dot(points[j + 1] - a, ab) < limit))
                    return j;
                // the start parameter of segment j is the end of segment j − 1 (or 0), already below
            }
            return hi - 1;
        }

        /// <summary>Casts segment k → k+1 exactly, or refines it against the curve.</summary>
        static bool CastSegment<TCaster>(ref TCaster caster, ref SearchBlock block, int k, out CastHit hit, out float hitTime)
            where TCaster : ISegmentCaster
        {
            double ta = block.StartTime + k * block.Step;
            double tb = ta + block.Step;
            if (block.Refine)
                return Refine(ref caster, ref block, ta, tb, block.Positions[k], block.Positions[k + 1], 0, out hit, out hitTime);
            return CastExact(ref caster, ref block, ta, tb, block.Positions[k], block.Positions[k + 1], out hit, out hitTime);
        }

        /// <summary>
        /// Analytic refinement of the curve between ta and tb. The chord sits at most s = |a|·(tb−ta)²/8 from the curve
        /// (the sagitta). While s exceeds the tolerance, a chord cast inflated by s decides whether the curve can touch
        /// anything here at all (a corner only the chord cuts is rejected), then the interval is halved, earlier half first.
        /// Once s is within tolerance the chord is cast exactly. A chord s away from the curve meets a surface crossed at
        /// incidence θ up to s / sin θ away from the curve's contact, along the surface; sin θ = |n·d̂| for the unit chord
        /// direction d̂ and the hit normal n, so the halving goes on while s &gt; tolerance·|n·d̂|: the landing point, not
        /// only the path, ends within the tolerance. Each descent is paid from a per-prediction budget, so grazing contact
        /// cannot multiply the work without bound; past it the last exact chord's contact stands.
        /// </summary>
        static bool Refine<TCaster>(ref TCaster caster, ref SearchBlock block, double ta, double tb, Vector2 pa, Vector2 pb,
            int depth, out CastHit hit, out float hitTime)
            where TCaster : ISegmentCaster
        {
            float sagitta = CurveBound(block.Curve.MaxAcceleration, tb - ta);
            bool canDescend = depth < PredictionLimits.MaxRefinementDepth && block.RefinementBudget >= 2;
            if (sagitta > block.Tolerance && canDescend)
            {
                block.Casts++;
                if (!caster.Cast(new SweepQuery(pa, pb, Widen(sagitta), true, (float)ta, (float)tb), out hit))
                {
                    hitTime = 0f;
                    return false;
                }
                return Halve(ref caster, ref block, ta, tb, pa, pb, depth, out hit, out hitTime);
            }

            if (!CastExact(ref caster, ref block, ta, tb, pa, pb, out hit, out hitTime))
                return false;
            Vector2 chord = pb - pa;
            float incidence = Math.Abs(Vector2.Dot(hit.Normal, chord)); // |n·d̂|·|chord|
            if (!canDescend || hit.StartedInside || !(sagitta * chord.Length() > block.Tolerance * incidence))
                return true;
            return Halve(ref caster, ref block, ta, tb, pa, pb, depth, out hit, out hitTime);
        }

        /// <summary>Refines both halves of [ta, tb], earlier first, paying their two casts from the budget.</summary>
        static bool Halve<TCaster>(ref TCaster caster, ref SearchBlock block, double ta, double tb, Vector2 pa, Vector2 pb,
            int depth, out CastHit hit, out float hitTime)
            where TCaster : ISegmentCaster
        {
            block.RefinementBudget -= 2;
            double tm = 0.5 * (ta + tb);
            Vector2 pm = block.Curve.PositionAt((float)tm);
            return Refine(ref caster, ref block, ta, tm, pa, pm, depth + 1, out hit, out hitTime)
                || Refine(ref caster, ref block, tm, tb, pm, pb, depth + 1, out hit, out hitTime);
        }

        /// <summary>The paper's cast: t = ta + (d_hit / d_segment)·(tb − ta).</summary>
        static bool CastExact<TCaster>(ref TCaster caster, ref SearchBlock block, double ta, double tb, Vector2 pa, Vector2 pb,
            out CastHit hit, out float hitTime)
            where TCaster : ISegmentCaster
        {
            block.Casts++;
            if (!caster.Cast(new SweepQuery(pa, pb, block.Skin, false, (float)ta, (float)tb), out hit))
            {
                hitTime = 0f;
                return false;
            }
            float fraction = hit.Fraction >= 0f ? Math.Min(hit.Fraction, 1f) : 0f; // also maps NaN to 0
            hitTime = (float)(ta + fraction * (tb - ta));
            return true;
        }

        /// <summary>|a|·T²/8: the farthest a curve with acceleration at most |a| strays from its chord over time T.</summary>
        static float CurveBound(float maxAcceleration, double duration) => (float)(maxAcceleration * duration * duration * 0.125);

        static float Widen(float inflation) => inflation * (1f + k_InflationMargin) + k_InflationFloor;

        /// <summary>
        /// Largest distance of samples lo+1..hi−1 from the chord lo→hi. Distance to a segment is convex along each
        /// polyline segment, so the vertices bound the whole polyline.
        /// <para>
        /// With a = sample lo, u = chord, q = p − a, L² = |u|², c = q×u and s = q·u, the squared distance from p to the chord
        /// segment is (c² + o²)/L², where o = max(0, −s, s − L²) is how far (in units of L) the projection falls beyond an
        /// end: c/L is the distance to the chord's line and o/L the overshoot along it. The largest numerator is divided
        /// and rooted once, not once per sample (for a chord of length 0, the distance from a).
        /// </para>
        /// </summary>
        static float MaxDeviation(ReadOnlySpan<Vector2> points, int lo, int hi)
        {
            // In double: the products below are then exact to far below float noise, and nothing underflows for tiny chords.
            Vector2 a = points[lo];
            double ux = (double)points[hi].X - a.X, uy = (double)points[hi].Y - a.Y;
            double lengthSquared = ux * ux + uy * uy;
            double worst = 0.0;
            for (int i = lo + 1; i < hi; i++)
            {
                double qx = (double)points[i].X - a.X, qy = (double)points[i].Y - a.Y;
                double c = qx * uy - qy * ux;
                double s = qx * ux + qy * uy;
                double o = s < 0.0 ? -s : s > lengthSquared ? s - lengthSquared : 0.0;
                double squared = c * c + o * o;
                if (squared > worst)
                    worst = squared;
            }
            if (lengthSquared > 0.0)
                return (float)Math.Sqrt(worst / lengthSquared);

            for (int i = lo + 1; i < hi; i++) // a chord of length 0: the distance from its point
            {
                double squared = (points[i] - a).LengthSquared();
                if (squared > worst)
                    worst = squared;
            }
            return (float)Math.Sqrt(worst);
        }
    }
}
