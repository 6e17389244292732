using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Box2D.Tests
{
    /// <summary>
    /// <see cref="B2World.Sweep"/> (<c>td_world_sweep</c>) against closed forms: a probe of radius r (plus inflation) touches an
    /// edge or polygon (Box2D's skin 0.01) when their cores are σ = max(0.01, r + inflation) apart.
    /// </summary>
    public class SweepTests : RequiresBox2D
    {
        const float k_Tolerance = 0.0025f; // b2ShapeCast stops within 0.5·b2_linearSlop of σ

        static Native.Proxy Circle(float radius) => B2Geometry.MakeProxy(new[] { Vector2.Zero }, radius);

        static B2World FlatGround(long userId = 7)
        {
            var world = new B2World(Vector2.Zero);
            var edge = B2ShapeDef.Edge(new Vector2(-10f, 0f), new Vector2(10f, 0f));
            edge.UserId = userId;
            world.CreateBody(B2BodyType.Static, Vector2.Zero).CreateFixture(edge);
            return world;
        }

        [TestCase(0f)]
        [TestCase(0.1f)]
        public void FallingCircle_OntoAnEdge_StopsWhereTheCoreDistanceIsSigma(float inflation)
        {
            using B2World world = FlatGround();
            const float r = 0.25f;
            bool hit = world.Sweep(Circle(r), new Vector2(0.5f, 3f), new Vector2(0.5f, -1f), inflation, false, out Native.SweepHit h);
            Assert.That(hit, Is.True);
            float sigma = r + inflation; // the centre stops σ above the edge's core: y = σ on the way from 3 to −1
            Assert.That(h.Fraction, Is.EqualTo((3f - sigma) / 4f).Within(1e-5f));
            Assert.That(new[] { h.Px, h.Py, h.Nx, h.Ny }, Is.EqualTo(new[] { 0.5f, 0f, 0f, 1f }).Within(1e-5f));
            Assert.That(h.UserId, Is.EqualTo(7));
            Assert.That(h.StartedInside, Is.EqualTo(0));
        }

        [Test]
        public void Circle_PassingAboveOrStoppingShort_Misses()
        {
            using B2World world = FlatGround();
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(-5f, 1f), new Vector2(5f, 1f), 0f, false, out _), Is.False, "parallel, 0.75 clear");
            // The contact at y = 0.25 lies past the end at y = 0.3: an exact sweep reports nothing.
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(0f, 3f), new Vector2(0f, 0.3f), 0f, false, out _), Is.False, "stops short");
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(12f, 3f), new Vector2(12f, -1f), 0f, false, out _), Is.False, "beside the edge's end");
        }

        [Test]
        public void StartWithinSigma_MovingIn_IsStartedInside_MovingAway_OnlyConservative()
        {
            using B2World world = FlatGround();
            var probe = Circle(0.25f);
            var start = new Vector2(1f, 0.2f); // 0.05 inside σ = 0.25
            Assert.That(world.Sweep(probe, start, start + new Vector2(0.3f, -0.5f), 0f, false, out Native.SweepHit into), Is.True);
            Assert.That(into.StartedInside, Is.EqualTo(1));
            Assert.That(into.Fraction, Is.EqualTo(0f));
            Assert.That(new[] { into.Px, into.Py, into.Nx, into.Ny }, Is.EqualTo(new[] { 1f, 0f, 0f, 1f }).Within(1e-5f));

            Assert.That(world.Sweep(probe, start, start + new Vector2(0.3f, 0.5f), 0f, false, out _), Is.False, "exact, moving away");
            Assert.That(world.Sweep(probe, start, start + new Vector2(0.3f, 0.5f), 0f, true, out Native.SweepHit away), Is.True);
            Assert.That(away.StartedInside, Is.EqualTo(1));
            Assert.That(away.Fraction, Is.EqualTo(0f));
        }

        [Test]
        public void ConservativeHit_IsNeverLaterThanTheFirstTouch_AndWithinTheTolerance()
        {
            using B2World world = FlatGround();
            const float r = 0.3f;
            for (int k = 0; k < 12; k++)
            {
                // Descents from 20° to 85° below the horizontal; the first touch is where the centre's height is σ = r.
                double angle = (20.0 + 65.0 * k / 11.0) * Math.PI / 180.0;
                var start = new Vector2(-2f + 0.3f * k, 2f);
                Vector2 d = 6f * new Vector2((float)Math.Cos(angle), -(float)Math.Sin(angle));
                Assert.That(world.Sweep(Circle(r), start, start + d, 0f, true, out Native.SweepHit h), Is.True, $"angle {angle}");
                float touch = (start.Y - r) / -d.Y;
                float height = start.Y + h.Fraction * d.Y;
                Assert.That(h.Fraction, Is.LessThanOrEqualTo(touch + 1e-6f), $"angle {angle}: not after the first touch");
                Assert.That(height - r, Is.LessThanOrEqualTo(k_Tolerance + 1e-5f), $"angle {angle}: within b2ShapeCast's tolerance");
                Assert.That(h.StartedInside, Is.EqualTo(0));
            }
        }

        [Test]
        public void CircleAcrossABoxCorner_TouchesAtTheClosedFormFraction()
        {
            using var world = new B2World(Vector2.Zero);
            var box = B2ShapeDef.Polygon(new[] { new Vector2(1f, -1f), new Vector2(2f, -1f), new Vector2(2f, 0f), new Vector2(1f, 0f) });
            box.UserId = 3;
            world.CreateBody(B2BodyType.Static, Vector2.Zero).CreateFixture(box);
            // The centre runs along y = 0.1 above the top face; it meets the corner (1, 0) at distance σ = 0.25 when
            // (x − 1)² + 0.1² = 0.25², i.e. x = 1 − √0.0525.
            const float sigma = 0.25f;
            Assert.That(world.Sweep(Circle(sigma), new Vector2(-1f, 0.1f), new Vector2(3f, 0.1f), 0f, false, out Native.SweepHit h), Is.True);
            double x = 1.0 - Math.Sqrt(sigma * sigma - 0.01);
            Assert.That(h.Fraction, Is.EqualTo((x + 1.0) / 4.0).Within(1e-5));
            Assert.That(h.Px, Is.EqualTo(1f).Within(1e-5f));
            Assert.That(h.Py, Is.EqualTo(0f).Within(1e-5f));
            Assert.That(h.Nx, Is.EqualTo((x - 1.0) / sigma).Within(1e-4));
            Assert.That(h.Ny, Is.EqualTo(0.1 / sigma).Within(1e-4));
            Assert.That(h.UserId, Is.EqualTo(3));
        }

        [Test]
        public void FixtureOnAMovedAndTurnedBody_IsSweptWhereTheBodyPutsIt()
        {
            using var world = new B2World(Vector2.Zero);
            // The edge (−1, 0)–(1, 0) on a body at (3, 1) turned a quarter turn is the vertical segment x = 3, y ∈ [0, 2].
            B2Body body = world.CreateBody(B2BodyType.Static, new Vector2(3f, 1f), MathF.PI / 2f);
            var edge = B2ShapeDef.Edge(new Vector2(-1f, 0f), new Vector2(1f, 0f));
            edge.UserId = 2;
            body.CreateFixture(edge);
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(0f, 1.5f), new Vector2(6f, 1.5f), 0f, false, out Native.SweepHit h), Is.True);
            Assert.That(h.Fraction, Is.EqualTo((3f - 0.25f) / 6f).Within(1e-5f));
            Assert.That(new[] { h.Px, h.Py, h.Nx, h.Ny }, Is.EqualTo(new[] { 3f, 1.5f, -1f, 0f }).Within(1e-5f));
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(0f, 3f), new Vector2(6f, 3f), 0f, false, out _), Is.False, "above its top end at y = 2");
            // 0.2 from it at the start: moving away is only a conservative contact.
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(2.8f, 1f), new Vector2(1f, 1f), 0f, false, out _), Is.False);
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(2.8f, 1f), new Vector2(1f, 1f), 0f, true, out Native.SweepHit inside), Is.True);
            Assert.That(inside.StartedInside, Is.EqualTo(1));
        }

        [TestCase(false)]
        [TestCase(true)]
        public void TwoEdges_TheNearerWins_AndAnExactTieGoesToTheLowerUserId(bool lowerFirst)
        {
            using var world = new B2World(Vector2.Zero);
            B2Body body = world.CreateBody(B2BodyType.Static, Vector2.Zero);
            void Add(float x0, float x1, float y, long id)
            {
                var e = B2ShapeDef.Edge(new Vector2(x0, y), new Vector2(x1, y));
                e.UserId = id;
                body.CreateFixture(e);
            }
            // Two identical edges (ids 4 and 9: the same fraction to the bit) and, on the right, a lower edge (id 1) under a
            // higher one (id 12).
            if (lowerFirst) { Add(-2f, 2f, 0f, 4); Add(-2f, 2f, 0f, 9); Add(5f, 7f, -0.5f, 1); Add(5f, 7f, 0.5f, 12); }
            else { Add(5f, 7f, 0.5f, 12); Add(5f, 7f, -0.5f, 1); Add(-2f, 2f, 0f, 9); Add(-2f, 2f, 0f, 4); }

            Assert.That(world.Sweep(Circle(0.2f), new Vector2(0f, 2f), new Vector2(0f, -2f), 0f, false, out Native.SweepHit tie), Is.True);
            Assert.That(tie.UserId, Is.EqualTo(4));
            Assert.That(tie.Fraction, Is.EqualTo((2f - 0.2f) / 4f).Within(1e-5f));

            Assert.That(world.Sweep(Circle(0.2f), new Vector2(6f, 2f), new Vector2(6f, -2f), 0f, false, out Native.SweepHit near), Is.True);
            Assert.That(near.UserId, Is.EqualTo(12), "the higher edge is met first despite its larger id");
            Assert.That(near.Fraction, Is.EqualTo((2f - 0.5f - 0.2f) / 4f).Within(1e-5f));
        }

        [Test]
        public void ChainChild_IsReportedWithItsIndex()
        {
            using var world = new B2World(Vector2.Zero);
            // Box2D 2.4.1 chains are solid on the right of their vertex order: right to left, the top is the outside.
            var chain = B2ShapeDef.Chain(new[] { new Vector2(6f, 1f), new Vector2(3f, 0f), new Vector2(0f, 0f), new Vector2(-3f, 1f) });
            chain.UserId = 5;
            world.CreateBody(B2BodyType.Static, Vector2.Zero).CreateFixture(chain);
            Assert.That(world.Sweep(Circle(0.25f), new Vector2(1.5f, 2f), new Vector2(1.5f, -1f), 0f, false, out Native.SweepHit h), Is.True);
            Assert.That(h.Child, Is.EqualTo(1));
            Assert.That(h.UserId, Is.EqualTo(5));
            Assert.That(h.Fraction, Is.EqualTo((2f - 0.25f) / 3f).Within(1e-5f));
        }

        [Test]
        public void MaskBits_SkipOtherCategories_AndNonFiniteInputIsNoHit()
        {
            using var world = new B2World(Vector2.Zero);
            var edge = B2ShapeDef.Edge(new Vector2(-5f, 0f), new Vector2(5f, 0f));
            edge.CategoryBits = 2;
            world.CreateBody(B2BodyType.Static, Vector2.Zero).CreateFixture(edge);
            var probe = Circle(0.25f);
            Assert.That(world.Sweep(probe, new Vector2(0f, 2f), new Vector2(0f, -2f), 0f, false, out _, maskBits: 2), Is.True);
            Assert.That(world.Sweep(probe, new Vector2(0f, 2f), new Vector2(0f, -2f), 0f, false, out _, maskBits: 1), Is.False);
            Assert.That(world.Sweep(probe, new Vector2(0f, float.NaN), new Vector2(0f, -2f), 0f, false, out _), Is.False);
            Assert.That(world.Sweep(probe, new Vector2(0f, 2f), new Vector2(0f, -2f), float.PositiveInfinity, true, out _), Is.False);
        }

        [Test]
        public void QueryAabb_NamesAChainOnce_AndCountsBeyondTheCapacity()
        {
            using var world = new B2World(Vector2.Zero);
            B2Body body = world.CreateBody(B2BodyType.Static, Vector2.Zero);
            var points = new Vector2[12];
            for (int i = 0; i < points.Length; i++) points[i] = new Vector2(i * 0.5f, 0f);
            B2Fixture chain = body.CreateFixture(B2ShapeDef.Chain(points)); // 11 children, all in the box
            B2Fixture box = body.CreateFixture(B2ShapeDef.Box(new Vector2(0.5f, 0.5f), new Vector2(2f, 2f)));
            B2Fixture far = body.CreateFixture(B2ShapeDef.Box(new Vector2(0.5f, 0.5f), new Vector2(40f, 2f)));
            var found = world.QueryAabb(new Vector2(-1f, -1f), new Vector2(7f, 3f));
            Assert.That(found, Is.EquivalentTo(new[] { chain, box }));
            Assert.That(found, Does.Not.Contain(far));
            Span<IntPtr> one = stackalloc IntPtr[1];
            Assert.That(world.QueryAabb(new Vector2(-1f, -1f), new Vector2(7f, 3f), one), Is.EqualTo(2));
            // Asked again (the per-thread set starts afresh), the chain is still found once.
            Assert.That(world.QueryAabb(new Vector2(-1f, -1f), new Vector2(7f, 3f)), Has.Count.EqualTo(2));
        }
    }
}
