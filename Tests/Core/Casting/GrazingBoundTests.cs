using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// The closed-form entry bounds of <c>CapsuleBound</c> against rays that run nearly along an edge of the obstacle and pass
    /// its corner within float rounding of the bound's widened radius, then sink slowly into the true radius before the edge
    /// ends. There the edge's extent test and the corner circle's discriminant are decided by rounding alone; a bound must still
    /// report the contact, and no later than it happens (a later or missing bound prunes a real contact). Truth: the exact
    /// entry in double of the ray into the parallelogram ab ⊕ −core grown by the radius, the earliest entry into the four
    /// capsules around its edges (each the earliest of its two end circles and its two offset sides within the edge's extent).
    /// </summary>
    public class GrazingBoundTests
    {
        const int k_Seed = 20261219;
        const int k_Cases = 150000;

        /// <summary>Which bound is checked: the parallelogram entry, the four-piece segment entry, or the point core's capsule entry.</summary>
        public enum Bound
        {
            Parallelogram,
            Segment,
            Point,
        }

        [TestCase(Bound.Parallelogram)]
        [TestCase(Bound.Segment)]
        [TestCase(Bound.Point)]
        public void EntryOfARayGrazingACorner_IsNeverLaterThanTheTouch(Bound bound)
        {
            var random = new Random(k_Seed + (int)bound);
            Span<Vector2> core = stackalloc Vector2[2];
            int touching = 0;
            for (int i = 0; i < k_Cases; i++)
            {
                Case(random, bound == Bound.Point, out Vector2 a, out Vector2 b, out Vector2 across, out float radius, core, out Vector2 acrossCore,
                    out Vector2 d, out float maxT);
                bool reported = bound == Bound.Parallelogram
                    ? CapsuleBound.ParallelogramEntry(a, b, across, radius, core, acrossCore, d, maxT, out float t)
                    : CapsuleBound.SegmentEntry(a, b, radius, core, bound == Bound.Point ? 1 : 2, d, maxT, out t);
                double truth = Truth(a, b, core[0], bound == Bound.Point ? core[0] : core[1], radius, d);
                if (!(truth <= maxT))
                    continue;

                touching++;
                string what = $"seed {k_Seed + (int)bound} case {i}: a ({a.X:R}, {a.Y:R}) b ({b.X:R}, {b.Y:R}) across ({across.X:R}, {across.Y:R}) " +
                    $"r {radius:R} core ({core[0].X:R}, {core[0].Y:R})..({core[1].X:R}, {core[1].Y:R}) d ({d.X:R}, {d.Y:R}) maxT {maxT:R}: touches at {truth:R}";
                Assert.That(reported, Is.True, what);
                Assert.That((double)t, Is.LessThanOrEqualTo(truth), what);
            }
            Assert.That(touching, Is.GreaterThan(k_Cases / 3), "enough rays reach the radius");
        }

        [Test]
        public void Cast_CapsuleSlidingPastASmallSegmentsEnd_FindsTheGrazingContact()
        {
            // One of the cases found by sweeping capsules as above past a segment much smaller than the probe: the probe's
            // side meets the segment's end 2·10⁻⁵ deep by the end of the sweep, a contact the narrow phase reports, and the
            // segment's own bound must not prune it.
            var a = new Vector2(-0.6682648f, -0.7828528f);
            var b = new Vector2(-0.4700667f, -0.8726109f);
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { a, b }, twoSided: false);
            var size = new Vector2(0.65343547f, 2.106925f);
            var end = new Vector2(-0.6696766f, 0.3031381f);
            float radius = 0.5f * size.X, half = 0.5f * size.Y - radius; // the capsule's core segment (0, ±half) and radius
            double truth = Truth(a, b, new Vector2(0f, -half), new Vector2(0f, half), radius, end);

            bool hit = new ReferenceCaster(world, ProbeShape.Capsule(size)).Cast(new SweepQuery(Vector2.Zero, end, 0f, false), out CastHit found);

            Assert.That(truth, Is.GreaterThan(0.5).And.LessThan(0.7), "the probe first touches the segment mid-sweep");
            Assert.That(hit, Is.True, "the sweep reports the contact at " + truth);
            Assert.That(found.Fraction, Is.EqualTo(truth).Within(1e-5));
        }

        // A ray nearly along one edge of P = ab ⊕ −core (slope k below it, 10⁻⁵..10⁻²), passing that edge's corner at the bound's
        // widened radius plus a hair (10⁻⁹..10⁻⁶ of the coordinates), so it sinks into the true radius a little along the edge.
        static void Case(Random random, bool point, out Vector2 a, out Vector2 b, out Vector2 across, out float radius, Span<Vector2> core,
            out Vector2 acrossCore, out Vector2 d, out float maxT)
        {
            float half = (float)LogUniform(random, 0.01, 2);
            double kind = random.NextDouble(), tilt = random.NextDouble() * Math.PI;
            core[0] = kind < 0.6 ? new Vector2(0f, -half) : kind < 0.7 ? new Vector2(-half, 0f) : new Vector2((float)(-half * Math.Cos(tilt)), (float)(-half * Math.Sin(tilt)));
            core[1] = -core[0];
            if (point)
            {
                core[0] = new Vector2(R(random, 0.2), R(random, 0.2));
                core[1] = core[0];
            }
            Vector2 along = core[1] - core[0];
            acrossCore = point ? default : new Vector2(-along.Y, along.X) / along.Length(); // as ProbeCore does

            double angle, length = LogUniform(random, 1e-3, 2);
            double ex, ey, gx = core[0].X - core[1].X, gy = core[0].Y - core[1].Y;
            do
            {
                angle = random.NextDouble() * 2 * Math.PI;
                ex = length * Math.Cos(angle);
                ey = length * Math.Sin(angle);
            }
            while (!point && Math.Abs(ex * gy - ey * gx) < 0.1 * length * Math.Sqrt(gx * gx + gy * gy));
            radius = (float)LogUniform(random, 1e-3, 2);

            // Corner c of P (offset from p0 = a − core0 by 0, e, e + g or g) and one of its two edges, pointing into P; n is the
            // edge's outward normal (away from the other edge at the corner).
            int corner = random.Next(4);
            double ox = corner == 1 || corner == 2 ? ex : 0, oy = corner == 1 || corner == 2 ? ey : 0;
            if (corner >= 2)
            {
                ox += gx;
                oy += gy;
            }
            double sx = corner == 0 || corner == 3 ? ex : -ex, sy = corner == 0 || corner == 3 ? ey : -ey;
            double qx = corner <= 1 ? gx : -gx, qy = corner <= 1 ? gy : -gy;
            bool alongE = point || random.NextDouble() < 0.5;
            double tx = alongE ? sx : qx, ty = alongE ? sy : qy, otherX = alongE ? qx : sx, otherY = alongE ? qy : sy;
            double edge = Math.Sqrt(tx * tx + ty * ty);
            tx /= edge;
            ty /= edge;
            double nx = -ty, ny = tx;
            if (nx * otherX + ny * otherY > 0)
            {
                nx = -nx;
                ny = -ny;
            }
            double k = LogUniform(random, 1e-5, 1e-2), norm = Math.Sqrt(1 + k * k);
            double vx = (tx - k * nx) / norm, vy = (ty - k * ny) / norm;
            double back = LogUniform(random, 1e-3, 3), travel = back + edge * random.NextDouble() * 2;
            d = new Vector2((float)(travel * vx), (float)(travel * vy));
            maxT = random.NextDouble() < 0.7 ? 1f : (float)(0.2 + 0.8 * random.NextDouble());

            // The corner relative to the ray's origin lies back along the ray and height below it; the height is the bound's
            // widened radius (its formula, from a first placement) plus a hair.
            double height = radius;
            a = b = default;
            for (int pass = 0; pass < 2; pass++)
            {
                double cx = back * vx - height * nx, cy = back * vy - height * ny;
                a = new Vector2((float)(cx - ox + core[0].X), (float)(cy - oy + core[0].Y));
                b = new Vector2((float)(a.X + ex), (float)(a.Y + ey));
                float ends = point ? L1(a - core[0]) + L1(b - core[0]) : L1(a - core[0]) + L1(b - core[0]) + L1(b - core[1]) + L1(a - core[1]);
                float widen = 1e-6f + 2e-6f * (ends + L1(d) + radius);
                height = radius + widen + LogUniform(random, 1e-9, 1e-6) * (1 + back);
            }
            double bx = (double)b.X - a.X, by = (double)b.Y - a.Y, bl = Math.Sqrt(bx * bx + by * by);
            across = new Vector2((float)(-by / bl), (float)(bx / bl)); // as PrimitiveBvh does for a node's axis
        }

        /// <summary>First t ≥ 0 at which t·d lies within <paramref name="radius"/> of P = ab ⊕ −(c0c1), in double.</summary>
        static double Truth(Vector2 a, Vector2 b, Vector2 c0, Vector2 c1, double radius, Vector2 d)
        {
            double[] x = { (double)a.X - c0.X, (double)b.X - c0.X, (double)b.X - c1.X, (double)a.X - c1.X };
            double[] y = { (double)a.Y - c0.Y, (double)b.Y - c0.Y, (double)b.Y - c1.Y, (double)a.Y - c1.Y };
            double ex = x[1] - x[0], ey = y[1] - y[0], gx = x[3] - x[0], gy = y[3] - y[0], det = ex * gy - ey * gx;
            if (det != 0)
            {
                // The origin inside P: −p0 = α·e + β·g with α, β in [0, 1].
                double alpha = (-x[0] * gy + y[0] * gx) / det, beta = (ex * -y[0] - ey * -x[0]) / det;
                if (alpha >= 0 && alpha <= 1 && beta >= 0 && beta <= 1)
                    return 0;
            }
            double t = double.PositiveInfinity;
            for (int i = 0; i < 4; i++)
                t = Math.Min(t, CapsuleEntry(x[i], y[i], x[(i + 1) % 4], y[(i + 1) % 4], radius, d.X, d.Y));
            return t;
        }

        // Entry of t·d into the capsule of the given radius around q0q1: 0 when the origin is within it, else the earliest of the
        // end circles |t·d − q| = radius and the offset sides (t·d − q0)·n = ±radius where the point projects onto the segment.
        static double CapsuleEntry(double x0, double y0, double x1, double y1, double radius, double dx, double dy)
        {
            double ex = x1 - x0, ey = y1 - y0, ee = ex * ex + ey * ey;
            double u = ee > 0 ? Math.Max(0, Math.Min(1, -(x0 * ex + y0 * ey) / ee)) : 0;
            double px = x0 + u * ex, py = y0 + u * ey;
            if (px * px + py * py <= radius * radius)
                return 0;
            double t = Math.Min(Circle(x0, y0, radius, dx, dy), Circle(x1, y1, radius, dx, dy));
            if (ee > 0)
            {
                double length = Math.Sqrt(ee), nx = -ey / length, ny = ex / length;
                double offset = -(x0 * nx + y0 * ny), rate = dx * nx + dy * ny;
                double side = offset > radius && rate < 0 ? (radius - offset) / rate : offset < -radius && rate > 0 ? (-radius - offset) / rate : -1;
                double along = ((side * dx - x0) * ex + (side * dy - y0) * ey) / length;
                if (side >= 0 && along >= 0 && along <= length)
                    t = Math.Min(t, side);
            }
            return t;
        }

        static double Circle(double qx, double qy, double radius, double dx, double dy)
        {
            double dd = dx * dx + dy * dy, h = dx * qx + dy * qy, c = qx * qx + qy * qy - radius * radius, disc = h * h - dd * c;
            return h > 0 && disc >= 0 ? c / (h + Math.Sqrt(disc)) : double.PositiveInfinity;
        }

        static double LogUniform(Random random, double lo, double hi) => Math.Exp(Math.Log(lo) + random.NextDouble() * (Math.Log(hi) - Math.Log(lo)));

        static float R(Random random, double scale) => (float)((random.NextDouble() * 2 - 1) * scale);

        static float L1(Vector2 v) => Math.Abs(v.X) + Math.Abs(v.Y);
    }
}
