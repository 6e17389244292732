using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>
    /// Every world shape × probe kind against a contact computed independently in the test (line heights, the circle
    /// quadratic, slabs in a box's frame, half-plane clipping, distance to a line), to ~1e-5 world units.
    /// Each world first gets a far decoy circle, so the expected surface id is 2.
    /// </summary>
    public class ReferenceCasterClosedFormTests
    {
        private const double k_Tolerance = 1e-5; // world units, in scenes of size ~10
        private static readonly double s_Sqrt2 = Math.Sqrt(2.0);

        private static IEnumerable<TestCaseData> ExactCases() => Cases("Exact");

        private static IEnumerable<TestCaseData> ConservativeCases() => Cases("Conservative");

        private static IEnumerable<TestCaseData> Cases(string mode)
        {
            // Flat chain y = 1.5; the probe falls from (0.3, 5) to (0.8, −2): contact when the centre height is 1.5 + the probe's
            // half-height (+ inflation), fraction = (h − 5) / (−2 − 5).
            var s = new Vector2(0.3f, 5f);
            var e = new Vector2(0.8f, -2f);
            var up = new Vector2(0f, 1f);
            yield return Named(Case("Chain_Point", Ground, ProbeShape.Point, s, e, 0f, (1.5 - 5.0) / -7.0, up, At(s, e, (1.5 - 5.0) / -7.0, 1.5f)), mode);
            yield return Named(Case("Chain_PointInflated", Ground, ProbeShape.Point, s, e, 0.25f, (1.75 - 5.0) / -7.0, up, At(s, e, (1.75 - 5.0) / -7.0, 1.5f)), mode);
            yield return Named(Case("Chain_Circle", Ground, ProbeShape.Circle(0.5f), s, e, 0f, (2.0 - 5.0) / -7.0, up, At(s, e, (2.0 - 5.0) / -7.0, 1.5f)), mode);
            yield return Named(Case("Chain_Box", Ground, ProbeShape.Box(new Vector2(1f, 0.8f)), s, e, 0f, (1.9 - 5.0) / -7.0, up, At(s, e, (1.9 - 5.0) / -7.0, 1.5f)), mode);
            yield return Named(Case("Chain_BoxInflated", Ground, ProbeShape.Box(new Vector2(1f, 0.8f)), s, e, 0.1f, (2.0 - 5.0) / -7.0, up, At(s, e, (2.0 - 5.0) / -7.0, 1.5f)), mode);
            yield return Named(Case("Chain_Capsule", Ground, ProbeShape.Capsule(new Vector2(0.6f, 2f)), s, e, 0f, (2.5 - 5.0) / -7.0, up, At(s, e, (2.5 - 5.0) / -7.0, 1.5f)), mode);

            // Chain along y = x; ray y = 1 from x = −3 to 7 meets it at x = 1; a disc of radius r when (1 − x)/√2 = r.
            Vector2 slantNormal = CastGeometry.Unit(-1.0, 1.0);
            var ss = new Vector2(-3f, 1f);
            var se = new Vector2(7f, 1f);
            yield return Named(Case("SlantedChain_Point", Slope, ProbeShape.Point, ss, se, 0f, 0.4, slantNormal, new Vector2(1f, 1f)), mode);
            double tr = (4.0 - 0.5 * s_Sqrt2) / 10.0;
            yield return Named(Case("SlantedChain_Circle", Slope, ProbeShape.Circle(0.5f), ss, se, 0f, tr, slantNormal,
                new Vector2((float)(-3.0 + 10.0 * tr + 0.5 / s_Sqrt2), (float)(1.0 - 0.5 / s_Sqrt2))), mode);

            foreach (SweepCase c in CircleCases())
            {
                yield return Named(c, mode);
            }

            foreach (SweepCase c in BoxCases())
            {
                yield return Named(c, mode);
            }

            foreach (SweepCase c in PolygonCases())
            {
                yield return Named(c, mode);
            }
        }

        // Circle centre (2, 1), radius 1.5.
        private static IEnumerable<SweepCase> CircleCases()
        {
            var centre = new Vector2(2f, 1f);
            var s = new Vector2(-4f, 1.7f);
            var e = new Vector2(6f, 0.2f);
            double t = CastGeometry.RayCircle(s, e - s, centre, 1.5);
            Vector2 p = Lerp(s, e, t);
            yield return Case("Circle_Point", Disc, ProbeShape.Point, s, e, 0f, t, Vector2.Normalize(p - centre), p);

            t = CastGeometry.RayCircle(s, e - s, centre, 2.0);
            Vector2 n = Vector2.Normalize(Lerp(s, e, t) - centre);
            yield return Case("Circle_Circle", Disc, ProbeShape.Circle(0.5f), s, e, 0f, t, n, centre + 1.5f * n);

            // A 1×1 box falling at x = 2.2 rests its bottom face on the circle's top (2, 2.5): centre height 3.
            yield return Case("Circle_BoxFace", Disc, ProbeShape.Box(Vector2.One), new Vector2(2.2f, 6f), new Vector2(2.2f, -2f), 0f,
                3.0 / 8.0, new Vector2(0f, 1f), new Vector2(2f, 2.5f));

            // The same box moving right at height 2.2 meets the circle with its lower-right corner (x + 0.5, 1.7).
            var bs = new Vector2(-3f, 2.2f);
            var be = new Vector2(3f, 2.2f);
            var corner = new Vector2(0.5f, -0.5f);
            t = CastGeometry.RayCircle(bs + corner, be - bs, centre, 1.5);
            Vector2 hitCorner = Lerp(bs, be, t) + corner;
            yield return Case("Circle_BoxCorner", Disc, ProbeShape.Box(Vector2.One), bs, be, 0f, t, Vector2.Normalize(hitCorner - centre), hitCorner);

            // A 1×3 capsule (radius 0.5, bottom cap centre 1 below its centre) falling at x = 2.4: cap circle meets at distance 2.
            var cs = new Vector2(2.4f, 8f);
            var ce = new Vector2(2.4f, -1f);
            var cap = new Vector2(0f, -1f);
            t = CastGeometry.RayCircle(cs + cap, ce - cs, centre, 2.0);
            n = Vector2.Normalize(Lerp(cs, ce, t) + cap - centre);
            yield return Case("Circle_Capsule", Disc, ProbeShape.Capsule(new Vector2(1f, 3f)), cs, ce, 0f, t, n, centre + 1.5f * n);
        }

        // Box centre (1, −1), size 4 × 2, rotated 30°: its top face has outward normal (−sin 30°, cos 30°).
        private static IEnumerable<SweepCase> BoxCases()
        {
            var s = new Vector2(-2f, 4f);
            var e = new Vector2(3f, -5f);
            double t = CastGeometry.RayOrientedBox(s, e - s, new Vector2(1f, -1f), new Vector2(4f, 2f), 30.0, out Vector2 n);
            yield return Case("Box_Point", Tilted, ProbeShape.Point, s, e, 0f, t, n, Lerp(s, e, t));

            Vector2 top = CastGeometry.Unit(-0.5, Math.Sqrt(0.75));
            double f = TopFaceFraction(new Vector2(0f, 4f), new Vector2(0f, -3f), 1.0 + 0.4);
            yield return Case("Box_Circle", Tilted, ProbeShape.Circle(0.4f), new Vector2(0f, 4f), new Vector2(0f, -3f), 0f, f, top,
                Lerp(new Vector2(0f, 4f), new Vector2(0f, -3f), f) - 0.4f * top);

            // The box's highest corner is its local (2, 1): world (1 + 2cos30 − sin30, −1 + 2sin30 + cos30). A 0.6 box falling at
            // x = 2.3 covers it and rests on it, centre 0.3 above.
            var corner = new Vector2((float)(1.0 + 2.0 * Math.Sqrt(0.75) - 0.5), (float)(-1.0 + 1.0 + Math.Sqrt(0.75)));
            f = (4.0 - (corner.Y + 0.3)) / 7.0;
            yield return Case("Box_Box", Tilted, ProbeShape.Box(new Vector2(0.6f, 0.6f)), new Vector2(2.3f, 4f), new Vector2(2.3f, -3f), 0f,
                f, new Vector2(0f, 1f), corner);

            // A 0.8 × 2 capsule: bottom cap (radius 0.4) centre 0.6 below the body centre reaches the top face at distance 0.4.
            var cap = new Vector2(0f, -0.6f);
            f = TopFaceFraction(new Vector2(0f, 5f) + cap, new Vector2(0f, -3f) + cap, 1.0 + 0.4);
            yield return Case("Box_Capsule", Tilted, ProbeShape.Capsule(new Vector2(0.8f, 2f)), new Vector2(0f, 5f), new Vector2(0f, -3f), 0f,
                f, top, Lerp(new Vector2(0f, 5f), new Vector2(0f, -3f), f) + cap - 0.4f * top);
        }

        // Triangle (0, 3), (2, 0), (−2, 0), given clockwise; its left face has outward normal (−3, 2)/√13.
        private static IEnumerable<SweepCase> PolygonCases()
        {
            var s = new Vector2(-3f, 2.5f);
            var e = new Vector2(3f, 0.5f);
            double t = CastGeometry.RayConvexPolygon(s, e - s, Triangle, out Vector2 n);
            yield return Case("Polygon_Point", Tri, ProbeShape.Point, s, e, 0f, t, n, Lerp(s, e, t));

            // Disc centre (−1, y): distance to the left face line is (2y − 3)/√13 = 0.3.
            Vector2 left = CastGeometry.Unit(-3.0, 2.0);
            double y = (0.3 * Math.Sqrt(13.0) + 3.0) / 2.0;
            yield return Case("Polygon_Circle", Tri, ProbeShape.Circle(0.3f), new Vector2(-1f, 5f), new Vector2(-1f, -1f), 0f,
                (5.0 - y) / 6.0, left, new Vector2(-1f, (float)y) - 0.3f * left);

            // A 1 × 0.5 box over the apex (0, 3) rests its bottom face on it: centre height 3.25.
            yield return Case("Polygon_Box", Tri, ProbeShape.Box(new Vector2(1f, 0.5f)), new Vector2(0.2f, 5f), new Vector2(0.2f, -1f), 0f,
                1.75 / 6.0, new Vector2(0f, 1f), new Vector2(0f, 3f));

            // A 0.6 × 1.6 capsule at x = 0.1: its bottom cap (radius 0.3, centre 0.5 below) touches the apex when
            // 0.1² + (y_cap − 3)² = 0.3².
            double yCap = 3.0 + Math.Sqrt(0.08);
            yield return Case("Polygon_Capsule", Tri, ProbeShape.Capsule(new Vector2(0.6f, 1.6f)), new Vector2(0.1f, 6f), new Vector2(0.1f, 0f), 0f,
                (6.0 - (yCap + 0.5)) / 6.0, CastGeometry.Unit(0.1, yCap - 3.0), new Vector2(0f, 3f));
        }

        [TestCaseSource(nameof(ExactCases))]
        public void Cast_ClosedFormScene_MatchesIndependentContact(SweepCase c)
        {
            Assert.That(double.IsNaN(c.Fraction), Is.False, "the test's own closed form found no contact");
            var world = new ReferenceWorld();
            world.AddCircle(new Vector2(100f, 100f), 1f);
            int id = c.Build(world);
            var caster = new ReferenceCaster(world, c.Probe);

            bool hit = caster.Cast(new SweepQuery(c.Start, c.End, c.Inflation, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.StartedInside, Is.False);
            Assert.That(h.SurfaceId, Is.EqualTo(id));
            Assert.That(h.Fraction, Is.EqualTo(c.Fraction).Within(k_Tolerance / (c.End - c.Start).Length()));
            Assert.That(Vector2.Distance(h.CenterOfMass, c.CenterOfMass), Is.LessThan(k_Tolerance), "centroid");
            Assert.That(Vector2.Distance(h.Normal, c.Normal), Is.LessThan(k_Tolerance), "normal");
            Assert.That(Vector2.Distance(h.Point, c.Point), Is.LessThan(k_Tolerance), "point");
        }

        [TestCaseSource(nameof(ConservativeCases))]
        public void Cast_ConservativeClosedFormScene_HitsNoLaterThanExact(SweepCase c)
        {
            var world = new ReferenceWorld();
            world.AddCircle(new Vector2(100f, 100f), 1f);
            c.Build(world);
            var caster = new ReferenceCaster(world, c.Probe);

            bool hit = caster.Cast(new SweepQuery(c.Start, c.End, c.Inflation, true), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.Fraction, Is.LessThanOrEqualTo(c.Fraction + k_Tolerance));
        }

        private static readonly Vector2[] Triangle = { new Vector2(0f, 3f), new Vector2(2f, 0f), new Vector2(-2f, 0f) };

        private static int Ground(ReferenceWorld w) =>
            w.AddEdgeChain(new[] { new Vector2(-10f, 1.5f), new Vector2(0f, 1.5f), new Vector2(10f, 1.5f) });

        private static int Slope(ReferenceWorld w) => w.AddEdgeChain(new[] { new Vector2(-5f, -5f), new Vector2(5f, 5f) });

        private static int Disc(ReferenceWorld w) => w.AddCircle(new Vector2(2f, 1f), 1.5f);

        private static int Tilted(ReferenceWorld w) => w.AddBox(new Vector2(1f, -1f), new Vector2(4f, 2f), 30f);

        private static int Tri(ReferenceWorld w) => w.AddPolygon(Triangle);

        // Fraction at which a point moving a → b reaches local height `height` in the tilted box's frame, checked to land on the face.
        private static double TopFaceFraction(Vector2 a, Vector2 b, double height)
        {
            double c = Math.Sqrt(0.75), sn = 0.5;
            double ly0 = -sn * (a.X - 1.0) + c * (a.Y + 1.0), ly1 = -sn * (b.X - 1.0) + c * (b.Y + 1.0);
            double f = (height - ly0) / (ly1 - ly0);
            double lx = c * (a.X + f * (b.X - a.X) - 1.0) + sn * (a.Y + f * (b.Y - a.Y) + 1.0);
            return Math.Abs(lx) < 2.0 ? f : double.NaN;
        }

        private static Vector2 Lerp(Vector2 a, Vector2 b, double t) =>
            new Vector2((float)(a.X + t * (b.X - a.X)), (float)(a.Y + t * (b.Y - a.Y)));

        private static Vector2 At(Vector2 a, Vector2 b, double t, float y) => new Vector2((float)(a.X + t * (b.X - a.X)), y);

        private static SweepCase Case(
            string name, Func<ReferenceWorld, int> build, ProbeShape probe, Vector2 s, Vector2 e, float inflation,
            double fraction, Vector2 normal, Vector2 point) =>
            new SweepCase(name, build, probe, s, e, inflation, fraction, normal, point);

        private static TestCaseData Named(SweepCase c, string mode) =>
            new TestCaseData(c).SetName(mode == "Exact" ? $"Cast_{c.Name}_MatchesClosedForm" : $"Cast{mode}_{c.Name}_HitsNoLaterThanClosedForm");
    }
}
