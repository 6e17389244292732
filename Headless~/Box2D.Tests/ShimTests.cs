using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Box2D.Tests
{
    public class ShimTests : RequiresBox2D
    {
        const float k_Slop = 0.005f; // b2_linearSlop

        static B2Body Ground(B2World world, float top)
        {
            B2Body ground = world.CreateBody(B2BodyType.Static, new Vector2(0f, top - 0.5f));
            var box = B2ShapeDef.Box(new Vector2(50f, 0.5f));
            box.UserId = 7;
            Assert.That(ground.CreateFixture(box).IsNull, Is.False);
            return ground;
        }

        [Test]
        public void Version_Is24() => Assert.That(Box2DLibrary.Version / 10, Is.EqualTo(24)); // 2.4.1 still reports b2_version 2.4.0

        [Test]
        public void FreeFall_FollowsSymplecticEuler()
        {
            // Box2D integrates v += h·g, then x += h·v (no damping): after n steps y = y0 + h²·g·n(n+1)/2.
            using var world = new B2World(new Vector2(0f, -9.81f));
            B2Body ball = world.CreateBody(B2BodyType.Dynamic, new Vector2(0f, 100f));
            ball.CreateFixture(B2ShapeDef.Circle(Vector2.Zero, 0.5f));
            const float h = 0.02f;
            for (int i = 0; i < 30; i++) world.Step(h);
            double expected = 100.0 - 9.81 * h * h * 30 * 31 / 2.0;
            Assert.That(ball.Position.Y, Is.EqualTo(expected).Within(1e-3));
            Assert.That(ball.LinearVelocity.Y, Is.EqualTo(-9.81 * h * 30).Within(1e-3));
        }

        [Test]
        public void DroppedBall_BeginsContactOnce_AndComesToRestOnTheSurface()
        {
            using var world = new B2World(new Vector2(0f, -9.81f));
            Ground(world, 0f);
            B2Body ball = world.CreateBody(B2BodyType.Dynamic, new Vector2(0f, 3f), 0f, 1);
            var circle = B2ShapeDef.Circle(Vector2.Zero, 0.5f);
            circle.UserId = 42;
            ball.CreateFixture(circle);
            int begins = 0;
            long[] users = new long[2];
            for (int i = 0; i < 200; i++)
            {
                world.Step(0.02f);
                foreach (var e in world.Events)
                {
                    if (e.Begin == 0) continue;
                    begins++;
                    users[0] = Math.Min(e.UserA, e.UserB);
                    users[1] = Math.Max(e.UserA, e.UserB);
                    Assert.That(e.PointCount, Is.EqualTo(1));
                    Assert.That(Math.Abs(e.NormalY), Is.EqualTo(1f).Within(1e-5f));
                }
            }
            Assert.That(begins, Is.EqualTo(1));
            Assert.That(users, Is.EqualTo(new long[] { 7, 42 }));
            // At rest the circle sits on the box's skin, within the linear slop Box2D allows.
            Assert.That(ball.Position.Y, Is.EqualTo(0.5f + B2ShapeDef.PolygonRadius).Within(2f * k_Slop));
        }

        [Test]
        public void RayCast_ReportsEveryCrossedFixture_NearestFirst()
        {
            using var world = new B2World(Vector2.Zero);
            B2Body a = world.CreateBody(B2BodyType.Static, new Vector2(5f, 0f));
            var box = B2ShapeDef.Box(new Vector2(1f, 1f));
            box.UserId = 1;
            a.CreateFixture(box);
            var circle = B2ShapeDef.Circle(new Vector2(10f, 0f), 1f);
            circle.UserId = 2;
            a.CreateFixture(circle);
            Span<Native.RayHit> hits = stackalloc Native.RayHit[4];
            int n = world.RayCast(new Vector2(0f, 0f), new Vector2(20f, 0f), hits);
            Assert.That(n, Is.EqualTo(2));
            // The box spans x ∈ [4, 6] (the ray test ignores the polygon skin); the circle starts at 14.
            Assert.That(hits[0].UserId, Is.EqualTo(1));
            Assert.That(hits[0].Px, Is.EqualTo(4f).Within(1e-5f));
            Assert.That(hits[0].Fraction, Is.EqualTo(0.2f).Within(1e-6f));
            Assert.That(hits[0].Nx, Is.EqualTo(-1f).Within(1e-6f));
            Assert.That(hits[1].UserId, Is.EqualTo(2));
            Assert.That(hits[1].Px, Is.EqualTo(14f).Within(1e-4f));
        }

        [Test]
        public void ShapeCast_StopsOnePolygonRadiusInsideTheSummedRadii()
        {
            // b2ShapeCast targets a core distance σ = max(b2_polygonRadius, rA + rB − b2_polygonRadius), within half a slop.
            var ground = B2Geometry.MakeProxy(new[] { new Vector2(-5f, 0f), new Vector2(5f, 0f) }, B2ShapeDef.PolygonRadius);
            var ball = B2Geometry.MakeProxy(new[] { Vector2.Zero }, 0.5f);
            bool hit = B2Geometry.ShapeCast(ground, B2Geometry.Transform(Vector2.Zero), ball, B2Geometry.Transform(new Vector2(0f, 3f)), new Vector2(0f, -4f), out var o);
            Assert.That(hit, Is.True);
            float travelled = 3f - (0.5f + B2ShapeDef.PolygonRadius - B2ShapeDef.PolygonRadius);
            Assert.That(o.Lambda * 4f, Is.EqualTo(travelled).Within(0.5f * k_Slop));
            Assert.That(o.Ny, Is.EqualTo(1f).Within(1e-4f));
        }

        [Test]
        public void Distance_BetweenCircleAndBox_IsTheGapOutsideBothRadii()
        {
            var box = B2Geometry.MakeProxy(new[] { new Vector2(-1f, -1f), new Vector2(1f, -1f), new Vector2(1f, 1f), new Vector2(-1f, 1f) }, B2ShapeDef.PolygonRadius);
            var ball = B2Geometry.MakeProxy(new[] { Vector2.Zero }, 0.25f);
            var d = B2Geometry.Distance(box, B2Geometry.Transform(Vector2.Zero), ball, B2Geometry.Transform(new Vector2(3f, 0f)));
            Assert.That(d.Distance, Is.EqualTo(3f - 1f - B2ShapeDef.PolygonRadius - 0.25f).Within(1e-5f));
        }

        [Test]
        public void CollinearPolygon_IsRejected_InsteadOfBecomingAUnitBox()
        {
            using var world = new B2World(Vector2.Zero);
            B2Body b = world.CreateBody(B2BodyType.Static, Vector2.Zero);
            var line = B2ShapeDef.Polygon(new[] { new Vector2(0f, 0f), new Vector2(1f, 0f), new Vector2(2f, 0f) });
            Assert.That(b.CreateFixture(line).IsNull, Is.True);
        }

        [TestCase(true, ExpectedResult = true)]
        [TestCase(false, ExpectedResult = false)]
        public bool FastSmallBall_StopsAtAThinEdge_OnlyWithContinuousPhysics(bool continuous)
        {
            using var world = new B2World(Vector2.Zero);
            world.SetContinuous(continuous);
            world.CreateBody(B2BodyType.Static, Vector2.Zero).CreateFixture(B2ShapeDef.Edge(new Vector2(-5f, 0f), new Vector2(5f, 0f)));
            B2Body ball = world.CreateBody(B2BodyType.Dynamic, new Vector2(0f, 1f));
            ball.CreateFixture(B2ShapeDef.Circle(Vector2.Zero, 0.05f));
            ball.SetVelocity(new Vector2(0f, -90f)); // 1.8 m per step at 50 Hz, under the 2 m cap
            for (int i = 0; i < 5; i++) world.Step(0.02f);
            return ball.Position.Y > 0f;
        }

        [Test]
        public void PreSolveFilter_DisablingTheContact_LetsTheBodyThrough()
        {
            using var world = new B2World(new Vector2(0f, -9.81f));
            Ground(world, 0f);
            Native.PreSolveFilter passAll = (a, b, nx, ny, n) => 0;
            world.SetPreSolve(passAll);
            B2Body ball = world.CreateBody(B2BodyType.Dynamic, new Vector2(0f, 1f));
            ball.CreateFixture(B2ShapeDef.Circle(Vector2.Zero, 0.25f));
            for (int i = 0; i < 60; i++) world.Step(0.02f);
            Assert.That(ball.Position.Y, Is.LessThan(-1f));
            GC.KeepAlive(passAll);
        }

        [Test]
        public void QueryAabb_AndIsTouching_SeeTheRestingBall()
        {
            using var world = new B2World(new Vector2(0f, -9.81f));
            B2Body ground = Ground(world, 0f);
            B2Body ball = world.CreateBody(B2BodyType.Dynamic, new Vector2(0f, 1f));
            B2Fixture f = ball.CreateFixture(B2ShapeDef.Circle(Vector2.Zero, 0.5f));
            Assert.That(ball.IsTouching(ground), Is.False);
            for (int i = 0; i < 100; i++) world.Step(0.02f);
            Assert.That(ball.IsTouching(ground), Is.True);
            var found = world.QueryAabb(new Vector2(-0.1f, 0.4f), new Vector2(0.1f, 0.6f));
            Assert.That(found, Does.Contain(f));
        }

        [Test]
        public void TimeOfImpact_OfAFallingBall_MatchesTheClosedForm()
        {
            var ground = B2Geometry.MakeProxy(new[] { new Vector2(-5f, 0f), new Vector2(5f, 0f) }, B2ShapeDef.PolygonRadius);
            var ball = B2Geometry.MakeProxy(new[] { Vector2.Zero }, 0.5f);
            var still = B2Geometry.Sweep(Vector2.Zero, Vector2.Zero, Vector2.Zero);
            var fall = B2Geometry.Sweep(Vector2.Zero, new Vector2(0f, 2f), new Vector2(0f, 0f));
            var state = B2Geometry.TimeOfImpact(ground, still, ball, fall, 1f, out float t);
            Assert.That(state, Is.EqualTo(B2Geometry.ToiState.Touching));
            // TOI targets a core distance of max(slop, rA + rB − 3·slop) within a quarter slop.
            float target = 0.5f + B2ShapeDef.PolygonRadius - 3f * k_Slop;
            Assert.That(2f * (1f - t), Is.EqualTo(target).Within(0.25f * k_Slop + 1e-5f));
        }
    }
}
