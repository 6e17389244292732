using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// <c>CapsuleBound.SegmentEntry</c>, the closed-form entry of a probe core (a point or a capsule's segment) into the
    /// radius around a segment, used by the reference caster to stand for a thin subtree, and <c>CapsuleBound.ParallelogramEntry</c>,
    /// the same entry for a capsule core found mostly without roots, used to order and prune subtrees. Truth: the first time the two
    /// segments come within the radius, found here in double by scanning the distance of the moving core to the segment
    /// (a segment-to-segment distance computed from the four end-to-segment distances and a crossing test) and bisecting.
    /// </summary>
    public class SegmentBoundTests
    {
        const int k_Seed = 20261218;
        const int k_Cases = 1500;

        // How far outside the radius a bound may say the core enters: the bounds widen the radius by 10⁻⁶ + 2·10⁻⁶ of the
        // coordinates (up to about 10⁻⁴ here), and a corner circle by that twice (GrazingBoundTests shows why).
        const double k_Slack = 2e-4;

        [Test]
        public void SegmentEntry_IsNeverLaterThanTheFirstTouch_AndCloseToIt()
        {
            var random = new Random(k_Seed);
            Span<Vector2> core = stackalloc Vector2[2];
            int touching = 0;
            for (int i = 0; i < k_Cases; i++)
            {
                var a = new Vector2(R(random, 3), R(random, 3));
                var b = random.NextDouble() < 0.1 ? a : a + new Vector2(R(random, 2), R(random, 2));
                int coreCount = random.NextDouble() < 0.3 ? 1 : 2;
                double half = coreCount == 1 ? 0 : random.NextDouble();
                double tilt = random.NextDouble() * Math.PI;
                core[0] = new Vector2((float)(-half * Math.Cos(tilt)), (float)(-half * Math.Sin(tilt)));
                core[1] = -core[0];
                if (coreCount == 1)
                    core[0] = new Vector2(R(random, 0.2), R(random, 0.2));
                var d = new Vector2(R(random, 6), R(random, 6));
                float radius = (float)(0.01 + random.NextDouble() * 0.8);

                bool reported = CapsuleBound.SegmentEntry(a, b, radius, core, coreCount, d, 1f, out float t);
                double truth = FirstTouch(a, b, radius, core[0], coreCount == 1 ? core[0] : core[1], d);
                string what = $"seed {k_Seed} case {i}: a {a} b {b} core {core[0]}..{(coreCount == 1 ? core[0] : core[1])} d {d} r {radius}";
                if (double.IsPositiveInfinity(truth))
                {
                    // Never within the radius: a bound may still report a grazing entry within float noise, never a deep one.
                    if (reported)
                        Assert.That(Gap(a, b, core[0], coreCount == 1 ? core[0] : core[1], t * (Vector2d)d), Is.LessThan(radius + k_Slack), what);
                    continue;
                }
                touching++;
                Assert.That(reported, Is.True, what + ": the core touches at " + truth);
                Assert.That(t, Is.LessThanOrEqualTo(truth + 1e-9), what + ": a bound never later than the touch");
                // Close to it: where the bound enters, the core is still within float noise of the radius (k_Slack), unless the
                // core started within it.
                if (truth > 0)
                    Assert.That(Gap(a, b, core[0], coreCount == 1 ? core[0] : core[1], t * (Vector2d)d), Is.LessThan(radius + k_Slack), what + ": and close to it");
            }
            Assert.That(touching, Is.GreaterThan(k_Cases / 5));
        }

        [Test]
        public void ParallelogramEntry_IsNeverLaterThanTheFirstTouch_AndCloseToIt()
        {
            var random = new Random(k_Seed + 1);
            Span<Vector2> core = stackalloc Vector2[2];
            int touching = 0, corners = 0, missed = 0;
            for (int i = 0; i < 4 * k_Cases; i++)
            {
                var a = new Vector2(R(random, 3), R(random, 3));
                double kind = random.NextDouble();
                // Mostly short segments (subtrees beside a metre-sized probe), some zero-length, some nearly parallel to the core.
                Vector2 b = kind < 0.05 ? a : a + new Vector2(R(random, kind < 0.8 ? 0.3 : 2), R(random, kind < 0.8 ? 0.3 : 2));
                double half = 0.05 + random.NextDouble();
                // The probes' cores are vertical or horizontal; any tilt is allowed.
                double tilt = random.NextDouble() < 0.6 ? Math.PI / 2 : random.NextDouble() < 0.3 ? 0 : random.NextDouble() * Math.PI;
                if (kind > 0.95)
                    tilt = Math.Atan2(b.Y - a.Y, b.X - a.X) + R(random, 0.15);
                core[0] = new Vector2((float)(-half * Math.Cos(tilt)), (float)(-half * Math.Sin(tilt)));
                core[1] = -core[0];
                var d = new Vector2(R(random, 6), R(random, 6));
                float radius = (float)(0.01 + random.NextDouble() * 0.8);
                float maxT = random.NextDouble() < 0.7 ? 1f : (float)random.NextDouble();

                bool reported = CapsuleBound.ParallelogramEntry(a, b, Normal(a, b), radius, core, Normal(core[1], core[0]), d, maxT, out float t);
                double truth = FirstTouch(a, b, radius, core[0], core[1], d);
                string what = $"seed {k_Seed + 1} case {i}: a {a} b {b} core {core[0]}..{core[1]} d {d} r {radius} maxT {maxT}";
                if (truth > maxT)
                {
                    // Never within the radius by maxT: a bound may still report a grazing entry within float noise, never a deep one.
                    if (reported)
                        Assert.That(Gap(a, b, core[0], core[1], t * (Vector2d)d), Is.LessThan(radius + k_Slack), what);
                    else
                        missed++;
                    continue;
                }
                touching++;
                Assert.That(reported, Is.True, what + ": the core touches at " + truth);
                Assert.That(t, Is.LessThanOrEqualTo(truth + 1e-9), what + ": a bound never later than the touch");
                if (truth > 0)
                {
                    // Tight: where it says the core enters, the core is within float noise of the radius (a looser bound would
                    // still be valid, but would order and prune subtrees worse).
                    Assert.That(Gap(a, b, core[0], core[1], t * (Vector2d)d), Is.LessThan(radius + k_Slack), what + ": and close to it");
                    // Where the core first touches at an end of either segment beside the other's end, the entry is on a
                    // corner circle of the parallelogram: most of these cases, as the segments are short.
                    if (EndToEnd(a, b, core[0], core[1], truth * (Vector2d)d, radius))
                        corners++;
                }
            }
            TestContext.WriteLine($"touching {touching}, corners {corners}, missed {missed}");
            Assert.That(touching, Is.GreaterThan(k_Cases / 2), "enough cases touch");
            Assert.That(missed, Is.GreaterThan(k_Cases / 2), "enough cases miss");
            Assert.That(corners, Is.GreaterThan(k_Cases / 8), "enough entries through a corner circle");
        }

        // Whether the nearest pair at the touch is an end of ab and an end of the core (a corner circle of the parallelogram).
        static bool EndToEnd(Vector2 a, Vector2 b, Vector2 c0, Vector2 c1, Vector2d shift, float radius)
        {
            Vector2d p = (Vector2d)a, q = (Vector2d)b, r = (Vector2d)c0 + shift, s = (Vector2d)c1 + shift;
            double ends = Math.Min(Math.Min((p - r).Length, (p - s).Length), Math.Min((q - r).Length, (q - s).Length));
            return ends < radius + 1e-6;
        }

        static Vector2 Normal(Vector2 a, Vector2 b)
        {
            double ex = (double)b.X - a.X, ey = (double)b.Y - a.Y, length = Math.Sqrt(ex * ex + ey * ey);
            return length > 0 ? new Vector2((float)(-ey / length), (float)(ex / length)) : new Vector2(0f, 1f);
        }

        static float R(Random random, double scale) => (float)((random.NextDouble() * 2 - 1) * scale);

        /// <summary>First t in [0, 1] with gap(t) ≤ radius: a scan of 2 000 steps, then bisection of the crossing step.</summary>
        static double FirstTouch(Vector2 a, Vector2 b, float radius, Vector2 c0, Vector2 c1, Vector2 d)
        {
            const int steps = 2000;
            var dd = (Vector2d)d;
            if (Gap(a, b, c0, c1, 0 * dd) <= radius)
                return 0;
            for (int k = 1; k <= steps; k++)
            {
                double t1 = (double)k / steps;
                if (Gap(a, b, c0, c1, t1 * dd) > radius)
                    continue;
                double lo = (double)(k - 1) / steps, hi = t1;
                for (int j = 0; j < 60; j++)
                {
                    double mid = 0.5 * (lo + hi);
                    if (Gap(a, b, c0, c1, mid * dd) <= radius)
                        hi = mid;
                    else
                        lo = mid;
                }
                return hi;
            }
            return double.PositiveInfinity;
        }

        /// <summary>Distance between segment ab and the core segment c0c1 moved by <paramref name="shift"/>, in double.</summary>
        static double Gap(Vector2 a, Vector2 b, Vector2 c0, Vector2 c1, Vector2d shift)
        {
            Vector2d p = (Vector2d)a, q = (Vector2d)b, r = (Vector2d)c0 + shift, s = (Vector2d)c1 + shift;
            if (Crosses(p, q, r, s))
                return 0;
            return Math.Min(Math.Min(PointSegment(r, p, q), PointSegment(s, p, q)), Math.Min(PointSegment(p, r, s), PointSegment(q, r, s)));
        }

        static double PointSegment(Vector2d x, Vector2d a, Vector2d b)
        {
            Vector2d e = b - a;
            double ee = e.Dot(e);
            double u = ee > 0 ? Math.Max(0, Math.Min(1, (x - a).Dot(e) / ee)) : 0;
            return (x - (a + u * e)).Length;
        }

        static bool Crosses(Vector2d a, Vector2d b, Vector2d c, Vector2d d)
        {
            double o1 = (b - a).Cross(c - a), o2 = (b - a).Cross(d - a), o3 = (d - c).Cross(a - c), o4 = (d - c).Cross(b - c);
            return o1 * o2 < 0 && o3 * o4 < 0;
        }

        readonly struct Vector2d
        {
            readonly double m_X, m_Y;
            public Vector2d(double x, double y) { m_X = x; m_Y = y; }
            public static explicit operator Vector2d(Vector2 v) => new Vector2d(v.X, v.Y);
            public static Vector2d operator +(Vector2d p, Vector2d q) => new Vector2d(p.m_X + q.m_X, p.m_Y + q.m_Y);
            public static Vector2d operator -(Vector2d p, Vector2d q) => new Vector2d(p.m_X - q.m_X, p.m_Y - q.m_Y);
            public static Vector2d operator *(double k, Vector2d p) => new Vector2d(k * p.m_X, k * p.m_Y);
            public double Dot(Vector2d q) => m_X * q.m_X + m_Y * q.m_Y;
            public double Cross(Vector2d q) => m_X * q.m_Y - m_Y * q.m_X;
            public double Length => Math.Sqrt(Dot(this));
        }
    }
}
