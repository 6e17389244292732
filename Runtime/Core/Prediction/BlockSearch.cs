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

        /// <summary>Polyline (fixed-step) blocks: how the block's samples bend, from their second differences (<see cref="PathBend"/>).</summary>
        public PathBend Bend;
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

        /// <summary>Whether a conservative hit may guess the contact segment from its plane (<see cref="BlockSearch"/>); off inside a span a guess skipped.</summary>
        public bool Guessing;

        /// <summary>The segment after a guessed one that came back clear: a span starting there within reach peels its first step (<see cref="BlockSearch"/>); −1 for none.</summary>
        public int PeelAt;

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
    /// A chord from sample lo to sample hi is cast <i>conservatively</i>, inflated by a bound on the largest distance of the
    /// true path between them from the chord (for the fixed-step polyline, from the samples' second differences; for a curve
    /// with acceleration at most |a| over time T, |a|·T²/8). Everything the path can touch lies inside that inflated sweep, so a miss
    /// clears all segments at once; a hit splits the span in halves, earlier half first, down to single segments that are
    /// cast exactly. Results are identical to casting every segment; the cost is one cast for a clear span and about
    /// one per halving to locate a contact.
    /// </para>
    /// </summary>
    internal static class BlockSearch
    {
        /// <summary>
        /// Absolute margin on conservative inflations: the inflation is skin + bound in float, which may round down by half
        /// an ulp of the skin (at most 2⁻²⁴·<see cref="PredictionLimits.MaxContactOffset"/> ≈ 6·10⁻⁸), eating a bound far
        /// smaller than the skin. The bounds themselves need no relative margin: the polyline's carries the rounding slack of
        /// <see cref="LargestBend"/> (≥ 2⁻²⁰ of it, against 2⁻²⁴ lost when it is rounded to float), the curve's the
        /// sample-rounding term of <see cref="CurveSweep"/> (at least 2⁻¹⁷ of it, as its scale is at least 8·|a|·T²/8).
        /// </summary>
        const float k_InflationFloor = 1e-6f;

        /// <summary>Sample-rounding allowance of the curve's inflation per unit of <see cref="RoundingScale"/> (16·2⁻²⁴; see <see cref="CurveSweep"/>).</summary>
        const double k_CurveRounding = 16.0 / (1 << 24);

        /// <summary>
        /// Chord parameter kept back from a conservative hit's fraction before skipping (<see cref="FirstReachable"/>): the
        /// 10⁻⁴ by which <see cref="SweepQuery"/> lets a caster report a conservative hit late (an engine's time-of-impact
        /// tolerance; Unity's shape casts are Box2D's). It also covers the rounding of the parameter comparisons below
        /// (about 3·2⁻²⁴) and of a float fraction (2⁻²⁴ more), which the inflations' own slack, about 2⁻²⁴·⌊n²/4⌋·4/n for n
        /// segments (<see cref="LargestBend"/>), does not cover alone for spans of two or three segments. Without it a caster
        /// late by 0.9·10⁻⁴ loses landings that casting every step finds (ConservativeSkipTests).
        /// </summary>
        const float k_SkipMargin = 1e-4f;

        /// <summary>
        /// Finds the earliest exact contact on segments lo..hi−1. <c>probe</c> false skips this span's own conservative
        /// cast and goes straight to its halves: used for a later half whose earlier sibling came back clear, where the
        /// parent's hit most likely lies, so its cast would only repeat the parent's answer. Not when the parent's hit
        /// came at its very start (its inflated probe overlapped something there, often a surface the path has just
        /// passed): that says nothing of the later half, which is probed. Skipping a test never changes the result, only
        /// which casts are spent.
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

            bool laterHalfHolds = !probe; // whether the hit that sent the search here most likely lies in the later half
            if (probe)
            {
                Vector2 from = block.Positions[lo], to = block.Positions[hi];
                float inflation = block.Skin + Widen(block.OnCurve
                    ? CurveSweep(block.Curve, block.StartTime + lo * block.Step, block.StartTime + hi * block.Step, from, to, out from, out to)
                    : block.Bend.SpanSweep(hi - lo, from, to, out from, out to));
                block.Casts++;
                if (!caster.Cast(new SweepQuery(from, to, inflation, true,
                    (float)(block.StartTime + lo * block.Step), (float)(block.StartTime + hi * block.Step)), out CastHit reach))
                {
                    segment = -1;
                    hit = default;
                    hitTime = 0f;
                    return false;
                }

                if (!(reach.Fraction > k_SkipMargin) && ((lo == 0 && block.StepBase == 0) || lo == block.PeelAt))
                {
                    // The span starts within reach of a surface: the ground a body jumps from, or the one a guess reached a step
                    // too early. Its first step is cast exactly (an exact cast ignores the surface it leaves; after a guess,
                    // whose segment proved the start clear, the TOI question first), then the rest is probed afresh from one
                    // step out, instead of halving spans that all start within reach.
                    block.PeelAt = -1;
                    return GuessedSegment(ref caster, ref block, lo, out segment, out hit, out hitTime)
                        || (lo + 1 < hi && FirstHit(ref caster, ref block, lo + 1, hi, true, out segment, out hit, out hitTime));
                }

                // Nothing lies within the inflated sweep before the chord parameter the conservative hit reports, so every
                // segment wholly covered by chord parameters below it is clear: resume at the first one that may touch.
                laterHalfHolds = reach.Fraction > k_SkipMargin;
                int first = FirstReachable(ref block, lo, hi, from, to, reach.Fraction);
                if (GuessContact(ref block, first, hi, reach, inflation, out int guess))
                {
                    // Segments first..guess−1 (one span, cast conservatively, or nothing), then the guessed segment exactly,
                    // then the rest: in path order, so the earliest contact still wins whatever the guess. The span before the
                    // guess is searched without guesses: a contact there means the plane misled (a surface moving towards
                    // the body, or one curving up to meet it), and guessing again from such planes only adds casts.
                    if (guess > first)
                    {
                        bool guessing = block.Guessing;
                        block.Guessing = false;
                        bool earlier = FirstHit(ref caster, ref block, first, guess, true, out segment, out hit, out hitTime);
                        block.Guessing = guessing;
                        if (earlier)
                            return true;
                    }
                    if (GuessedSegment(ref caster, ref block, guess, out segment, out hit, out hitTime))
                        return true;
                    block.PeelAt = guess + 1; // a guess a step short leaves the body within reach of the surface it aimed at
                    return guess + 1 < hi && FirstHit(ref caster, ref block, guess + 1, hi, true, out segment, out hit, out hitTime);
                }
                if (first > lo)
                    return FirstHit(ref caster, ref block, first, hi, false, out segment, out hit, out hitTime);
            }

            int mid = (lo + hi) >> 1;
            return FirstHit(ref caster, ref block, lo, mid, true, out segment, out hit, out hitTime)
                || FirstHit(ref caster, ref block, mid, hi, !laterHalfHolds, out segment, out hit, out hitTime);
        }

        /// <summary>
        /// The first segment of lo..hi−1 that the inflated sweep of the chord <paramref name="from"/> → <paramref name="to"/> may
        /// touch, given that it touches nothing below chord parameter <paramref name="fraction"/>. Each path point lies within
        /// the inflation of a chord point: for a curve, the chord point of the same time (parameter k/n for sample k, in
        /// between for the curve between samples); for a polyline, of the same parameter too (<see cref="PathBend.SpanSweep"/>),
        /// so also of its closest chord point, whose parameter varies monotonically along each segment. A segment whose end
        /// parameters are both below the fraction is covered by clear sweep and skipped. A fraction of 0, NaN, or a caster
        /// that reports a later fraction than the true first contact would break this: <see cref="SweepQuery"/> requires a
        /// conservative hit's fraction to be at most the first contact's.
        /// </summary>
        static int FirstReachable(ref SearchBlock block, int lo, int hi, Vector2 from, Vector2 to, float fraction)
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

            Vector2 a = from;
            Vector2 ab = to - a;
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

        /// <summary>
        /// The segment of first..hi−1 on which the path most likely reaches the surface a conservative hit found, from the plane
        /// of that hit: where the inflated probe touched, its centre <see cref="CastHit.CenterOfMass"/> stood <c>inflation</c>
        /// farther out along the hit's normal than the probe with only the skin would when touching the same plane, so the
        /// path reaches that plane at the first sample x with (x − centre)·n ≤ skin − inflation; the guess is the segment
        /// ending there. A guess only orders the casts (<see cref="FirstHit"/> still proves every earlier segment clear
        /// before it accepts one), so a curved or tilted surface costs casts, never the answer. False when the hit carries
        /// no usable plane (a hit at the span's start: the inflated probe overlapped from the outset, or a moving-terrain caster
        /// answered 0), when no sample of the span reaches it, or when the span is too short to gain from a guess.
        /// </summary>
        static bool GuessContact(ref SearchBlock block, int first, int hi, in CastHit reach, float inflation, out int guess)
        {
            guess = -1;
            if (!block.Guessing || hi - first < 3 || reach.StartedInside || !(reach.Fraction > k_SkipMargin))
                return false; // a hit at the start (an inflated probe already overlapping, a moving caster's 0) carries no plane
            Vector2 normal = reach.Normal;
            float lengthSquared = normal.X * normal.X + normal.Y * normal.Y;
            if (!(lengthSquared > 0.25f && lengthSquared < 4f) || !(reach.CenterOfMass.X - reach.CenterOfMass.X == 0f && reach.CenterOfMass.Y - reach.CenterOfMass.Y == 0f))
                return false;
            float threshold = (block.Skin - inflation) * (float)Math.Sqrt(lengthSquared);
            ReadOnlySpan<Vector2> points = block.Positions;
            Vector2 centre = reach.CenterOfMass;
            for (int k = first + 1; k <= hi; k++)
            {
                if (Vector2.Dot(points[k] - centre, normal) <= threshold)
                {
                    guess = k - 1;
                    return true;
                }
            }
            return false;
        }

        /// <summary>
        /// The guessed segment k, every segment before it proven clear: a fixed-step search in continuous mode asks the
        /// engine's time-of-impact question first (<see cref="EngineContact.ResolveExpected"/>), since that is where the
        /// contact most likely registers; otherwise the segment is searched like any other. The launch segment is excluded
        /// (its start may lie within the skin, which only the skin cast reports).
        /// </summary>
        static bool GuessedSegment<TCaster>(ref TCaster caster, ref SearchBlock block, int k, out int segment, out CastHit hit, out float hitTime)
            where TCaster : ISegmentCaster
        {
            if (!block.EngineRule || block.Detection != CollisionDetection.Continuous || block.StepBase + k == 0)
                return FirstHit(ref caster, ref block, k, k + 1, true, out segment, out hit, out hitTime);
            segment = k;
            return EngineContact.ResolveExpected(ref caster, ref block, k, out hit, out hitTime);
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
        /// (the sagitta). While s exceeds the tolerance, a chord cast inflated by s (and the samples' rounding, <see cref="CurveSweep"/>) decides whether the curve can touch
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
                float inflation = Widen(CurveSweep(block.Curve, ta, tb, pa, pb, out Vector2 from, out Vector2 to));
                if (!caster.Cast(new SweepQuery(from, to, inflation, true, (float)ta, (float)tb), out hit))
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
        internal static bool CastExact<TCaster>(ref TCaster caster, ref SearchBlock block, double ta, double tb, Vector2 pa, Vector2 pb,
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

        static float Widen(float inflation) => inflation + k_InflationFloor;

        /// <summary>
        /// The conservative sweep of the curve from time ta (at <paramref name="pa"/>) to tb (at <paramref name="pb"/>): the chord
        /// to cast (<paramref name="from"/> → <paramref name="to"/>) and its inflation beyond the skin.
        /// <para>
        /// Centred on the chord, the inflation is the distance bound |a|·T²/8 plus the rounding of the float samples. A sample is
        /// <see cref="AnalyticTrajectory.PositionAt"/> at a float time, x0 + v0·t + a·t²/2 summed in float: a handful of
        /// roundings, each at most 2⁻²⁴ of the terms, put it within 3·2⁻²⁴·S per component (√2 of that in length) of the
        /// curve, S = <see cref="RoundingScale"/> at tb. A sample and the chord's two ends each off by that move the sample's
        /// distance from the chord by at most twice it: 6√2·2⁻²⁴·S &lt; 16·2⁻²⁴·S. The same term covers the float times: a time
        /// off by 2⁻²⁴·t lengthens the span by at most 2⁻²³·tb, which grows |a|·T²/8 by at most |a|·T·tb·2⁻²⁵ ≤ 2⁻²⁵·S, and
        /// the float evaluation of the bound itself (a few 2⁻²⁴ of it, and |a|·T²/8 ≤ S/8). Without this term a launch far
        /// from the origin (coordinates of 10⁴ and more), or a path through the origin after travelling far, has samples
        /// outside the inflated sweep by many times the bound (InflationMarginTests).
        /// </para>
        /// But the curve bends one way only: its acceleration always points along gravity's
        /// <see cref="ControllerGravity.Down"/> with a size between 0 and |a| (plain gravity, or a rise or fall multiplier, all
        /// ≥ 0, or none past the terminal speed), so its distance from the chord point of the same time is
        /// −Down·∫G(t, s)·α(s) ds with the Green's function G ≥ 0 of the interval (∫G ds = (t − ta)·(tb − t)/2 ≤ T²/8): a point
        /// of the segment from 0 to −Down·|a|·T²/8. The chord shifted by half of that, against gravity, holds the curve within
        /// half the bound, plus the same sample rounding, a 2⁻²⁰ share of the bound for the float direction and the bound's
        /// own rounding, and the rounding of the shifted ends (2⁻²² of their coordinates). The narrower of the two is returned.
        /// </summary>
        static float CurveSweep(in AnalyticTrajectory curve, double ta, double tb, Vector2 pa, Vector2 pb, out Vector2 from, out Vector2 to)
        {
            const double directionSlack = 0.5 + 1.0 / (1 << 20);
            const double shiftRounding = 1.0 / (1 << 22);
            double bound = CurveBound(curve.MaxAcceleration, tb - ta);
            double rounding = k_CurveRounding * RoundingScale(curve, tb);
            float centred = (float)(bound + rounding);
            from = pa;
            to = pb;
            Vector2 down = curve.Gravity.Down;
            if (!(bound > 0.0) || down == Vector2.Zero)
                return centred;
            var shift = new Vector2((float)(-0.5 * bound * down.X), (float)(-0.5 * bound * down.Y));
            double ends = Math.Max(FiniteMath.LengthL1(pa), FiniteMath.LengthL1(pb)) + 2.0 * FiniteMath.LengthL1(shift);
            double oneSided = bound * directionSlack + rounding + shiftRounding * ends;
            if (!(oneSided < centred))
                return centred;
            from = pa + shift;
            to = pb + shift;
            return (float)oneSided;
        }

        /// <summary>
        /// |x0|₁ + |v0|₁·t + |a|·t², a bound on the size of the terms summed for the curve's position up to time t (with
        /// controller gravity, the distance along gravity is at most |u0|·t + |a|·t²/2 and the part across it |v0|·t).
        /// </summary>
        static double RoundingScale(in AnalyticTrajectory curve, double t)
        {
            Vector2 start = curve.PositionAt(0f);
            Vector2 velocity = curve.VelocityAt(0f);
            return Math.Abs(start.X) + Math.Abs(start.Y) + (Math.Abs(velocity.X) + Math.Abs(velocity.Y)) * t + (double)curve.MaxAcceleration * t * t;
        }

        /// <summary>
        /// A bound on the largest second difference |x_{k+1} − 2·x_k + x_{k−1}| over the interior samples (world units), taken
        /// from the float samples themselves, so it describes the polyline the exact casts sweep, rounding included. For the
        /// engine's recurrence it is h·|v_{k+1} − v_k|: h²·|g| under plain gravity, less with damping or a speed cap.
        /// <para>
        /// In float: with D = x_{k+1} − x_k and D' = x_k − x_{k−1} each rounded, and d = D − D' rounded, every rounding is at
        /// most u = 2⁻²⁴ of its result per component, so the exact second difference lies within u·(1 + u)·(|d|₁ + |D|₁ + |D'|₁)
        /// of d (1-norms bound the 2-norm). The slack below, 2⁻²², covers that and the rounding of the bound's own sums;
        /// |d| is widened by 2⁻²⁰ for its square root.
        /// </para>
        /// </summary>
        internal static double LargestBend(ReadOnlySpan<Vector2> points)
        {
            const float slack = 1f / (1 << 22);
            const float rootSlack = 1f + 1f / (1 << 20);
            if (points.Length < 3)
                return 0.0;
            // max_k (|d_k| + slack·s_k) ≤ max_k |d_k| + slack·max_k s_k: one square root per block, not per sample.
            float worstSquared = 0f, worstSize = 0f;
            Vector2 before = points[1] - points[0];
            for (int k = 1; k + 1 < points.Length; k++)
            {
                Vector2 after = points[k + 1] - points[k];
                Vector2 d = after - before;
                float squared = d.X * d.X + d.Y * d.Y;
                float size = Math.Abs(d.X) + Math.Abs(d.Y) + Math.Abs(after.X) + Math.Abs(after.Y) + Math.Abs(before.X) + Math.Abs(before.Y);
                worstSquared = squared > worstSquared ? squared : worstSquared;
                worstSize = size > worstSize ? size : worstSize;
                before = after;
            }
            return (float)Math.Sqrt(worstSquared) * rootSlack + slack * worstSize;
        }

        /// <summary>
        /// How the samples bend (<see cref="PathBend"/>), measured from them: the size is <see cref="LargestBend"/>, the axis the
        /// longest second difference, the spread the farthest any second difference lies from the segment 0 → axis (in
        /// double, from the float differences) plus the same rounding allowance per sample as <see cref="LargestBend"/>'s.
        /// Damping, a terminal speed or a hook turn the second differences; the spread then says how far, and
        /// <see cref="PathBend.SpanSweep"/> keeps a sweep centred when a shifted one would be no narrower.
        /// </summary>
        internal static PathBend MeasuredBend(ReadOnlySpan<Vector2> points)
        {
            double size = LargestBend(points);
            if (points.Length < 3)
                return PathBend.OfSize(size);
            const double slack = 1.0 / (1 << 22);
            Vector2 axis = default;
            float longest = -1f;
            for (int k = 1; k + 1 < points.Length; k++)
            {
                Vector2 d = points[k + 1] - points[k] - (points[k] - points[k - 1]);
                float squared = d.X * d.X + d.Y * d.Y;
                if (squared > longest)
                {
                    longest = squared;
                    axis = d;
                }
            }

            double ax = axis.X, ay = axis.Y, axisSquared = ax * ax + ay * ay;
            double spread = 0.0;
            for (int k = 1; k + 1 < points.Length; k++)
            {
                Vector2 after = points[k + 1] - points[k];
                Vector2 before = points[k] - points[k - 1];
                Vector2 d = after - before;
                double along = axisSquared > 0.0 ? Math.Min(Math.Max((d.X * ax + d.Y * ay) / axisSquared, 0.0), 1.0) : 0.0;
                double rx = d.X - along * ax, ry = d.Y - along * ay;
                double rounding = slack * (Math.Abs(d.X) + Math.Abs(d.Y) + Math.Abs(after.X) + Math.Abs(after.Y) + Math.Abs(before.X) + Math.Abs(before.Y));
                spread = Math.Max(spread, Math.Sqrt(rx * rx + ry * ry) + rounding);
            }
            return new PathBend(size, axis, spread);
        }
    }
}
