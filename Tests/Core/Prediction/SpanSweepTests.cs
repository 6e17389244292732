using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// <see cref="PathBend.SpanSweep"/> on seeded blocks (<see cref="BendRuns"/>: plain, plain at moderate coordinates,
    /// measured) and random spans of them: every sample k of the span, and points a quarter, half and three quarters along
    /// each of its segments, lie within the returned radius of the point at the same parameter of the returned chord, in
    /// double; the radius never exceeds the centred one, Size·⌊n²/4⌋/2; an unshifted chord is the samples themselves, a
    /// shifted one both ends moved by one vector; under plain gravity at moderate coordinates the shift is taken and the
    /// radius is close to half the centred one.
    /// </summary>
    public class SpanSweepTests
    {
        const int k_Seed = 20261220;
        const int k_Blocks = 3000;
        const int k_SpansPerBlock = 5;

        /// <summary>
        /// Why the sweep of samples lo..hi does not hold them (or the points between), or null; also the radius and whether
        /// the chord was shifted.
        /// </summary>
        internal static string SweepViolation(Vector2[] samples, in PathBend bend, int lo, int hi, out float radius, out bool shifted)
        {
            int n = hi - lo;
            radius = bend.SpanSweep(n, samples[lo], samples[hi], out Vector2 from, out Vector2 to);
            shifted = from != samples[lo] || to != samples[hi];
            float centred = (float)(bend.Size * (n * n / 4) * 0.5);
            if (!(radius <= centred))
                return $"span {lo}..{hi}: radius {radius:R} above the centred {centred:R}";
            if (shifted)
            {
                Vector2 a = from - samples[lo], b = to - samples[hi];
                double scale = Math.Abs(samples[hi].X) + Math.Abs(samples[hi].Y) + Math.Abs(samples[lo].X) + Math.Abs(samples[lo].Y) + a.Length();
                if (!((a - b).Length() <= 2.5e-7 * scale))
                    return $"span {lo}..{hi}: the ends moved by {a} and {b}, not one shift";
            }
            double fx = from.X, fy = from.Y, dx = (double)to.X - from.X, dy = (double)to.Y - from.Y;
            for (int k = lo; k <= hi; k++)
            {
                for (int quarter = 0; quarter < (k < hi ? 4 : 1); quarter++)
                {
                    double s = quarter / 4.0;
                    Vector2 p = samples[k], q = samples[Math.Min(k + 1, hi)];
                    double px = p.X + s * ((double)q.X - p.X), py = p.Y + s * ((double)q.Y - p.Y);
                    double t = (k - lo + s) / n;
                    double ex = px - (fx + t * dx), ey = py - (fy + t * dy);
                    double distance = Math.Sqrt(ex * ex + ey * ey);
                    if (!(distance <= radius))
                        return $"span {lo}..{hi}{(shifted ? " (shifted)" : "")}: the point {s:R} along segment {k} lies {distance:R} from its chord point, radius {radius:R}";
                }
            }
            return null;
        }

        [TestCase(0, TestName = "SpanSweep_PlainBlocks_HoldEverySamplePointAtItsParameter")]
        [TestCase(1, TestName = "SpanSweep_PlainBlocksAtModerateCoordinates_HoldEverySamplePointAtItsParameter")]
        [TestCase(2, TestName = "SpanSweep_MeasuredBlocks_HoldEverySamplePointAtItsParameter")]
        public void SpanSweep_HoldsTheSpan(int kind)
        {
            int seed = k_Seed + kind;
            var random = new Random(seed);
            var failures = new List<string>();
            int spans = 0, shifts = 0, moderateSpans = 0;
            double widest = 0;
            string widestCase = "";
            for (int block = 0; block < k_Blocks; block++)
            {
                BendRuns.Run r = kind == 2 ? BendRuns.Measured(random) : BendRuns.Plain(random, kind == 1);
                int steps = r.Samples.Length - 1;
                for (int i = 0; i < k_SpansPerBlock; i++)
                {
                    int lo = i == 0 ? 0 : random.Next(steps);
                    int hi = i == 0 ? steps : lo + 1 + random.Next(steps - lo);
                    spans++;
                    string violation = SweepViolation(r.Samples, r.Bend, lo, hi, out float radius, out bool shifted);
                    if (violation != null)
                        failures.Add($"block {block} ({r.Case}): {violation}");
                    if (shifted)
                        shifts++;
                    int n = hi - lo;
                    if (kind == 1 && n >= 2)
                    {
                        // One-sided: W·(|axis|/2 + spread) against W·size, the spread a few percent of the axis here.
                        moderateSpans++;
                        double share = radius / (r.Bend.Size * (n * n / 4) * 0.5);
                        if (!shifted)
                            failures.Add($"block {block} ({r.Case}): span {lo}..{hi} not shifted under plain gravity");
                        if (share > widest)
                        {
                            widest = share;
                            widestCase = $"block {block} span {lo}..{hi} ({r.Case})";
                        }
                    }
                }
            }
            Assert.That(failures, Is.Empty, $"seed {seed}: {failures.Count} of {spans} spans; first: {(failures.Count > 0 ? failures[0] : "")}");
            TestContext.WriteLine($"{spans} spans, {shifts} shifted, one-sided / centred ≤ {widest:G4} over {moderateSpans} moderate spans");
            Assert.That(shifts, Is.GreaterThan(spans / 4), $"seed {seed}: shifted chords among the spans checked");
            if (kind == 1)
            {
                Assert.That(moderateSpans, Is.GreaterThan(k_Blocks * 3));
                Assert.That(widest, Is.LessThanOrEqualTo(0.52), $"seed {seed}: largest one-sided / centred radius, at {widestCase}");
            }
        }
    }
}
