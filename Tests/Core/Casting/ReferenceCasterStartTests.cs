using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>Sweeps that start touching or overlapping a shape, and zero-length sweeps.</summary>
    public class ReferenceCasterStartTests
    {
        private const float k_Tolerance = 1e-5f;

        private static ReferenceWorld Ground()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-5f, 0f), new Vector2(5f, 0f) });
            return world;
        }

        [Test]
        public void Cast_CircleRestingOnGroundMovingDown_ReportsStartedInside()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Circle(0.5f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 0.5f), new Vector2(1.5f, -1f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.StartedInside, Is.True);
            Assert.That(h.Fraction, Is.EqualTo(0f));
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(k_Tolerance));
            Assert.That(h.Point.X, Is.EqualTo(1f).Within(k_Tolerance));
            Assert.That(h.Point.Y, Is.EqualTo(0f).Within(k_Tolerance));
            Assert.That(h.CenterOfMass, Is.EqualTo(new Vector2(1f, 0.5f)));
        }

        [Test]
        public void Cast_CircleRestingOnGroundJumping_IgnoresGround()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Circle(0.5f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 0.5f), new Vector2(2f, 3f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_CircleRestingOnGroundSliding_IgnoresGround()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Circle(0.5f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 0.5f), new Vector2(3f, 0.5f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_CircleSunkIntoGroundMovingDown_ReportsClosestSurfacePoint()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Circle(0.5f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(-2f, 0.2f), new Vector2(-2f, -1f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.StartedInside, Is.True);
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(k_Tolerance));
            Assert.That(Vector2.Distance(h.Point, new Vector2(-2f, 0f)), Is.LessThan(k_Tolerance));
        }

        [Test]
        public void Cast_JumpingFromGroundIntoCeiling_ReportsCeiling()
        {
            ReferenceWorld world = Ground();
            int ceiling = world.AddBox(new Vector2(1f, 4f), new Vector2(4f, 1f), 0f);
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 1f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 0.5f), new Vector2(1f, 6f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.SurfaceId, Is.EqualTo(ceiling));
            Assert.That(h.StartedInside, Is.False);
            Assert.That(h.CenterOfMass.Y, Is.EqualTo(3f).Within(k_Tolerance));
            Assert.That(h.Normal.Y, Is.EqualTo(-1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_BoxProbeOverlappingBoxMovingIn_ReportsLeastPenetrationNormal()
        {
            var world = new ReferenceWorld();
            world.AddBox(Vector2.Zero, new Vector2(10f, 2f), 0f);
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 1f)));

            // Probe bottom at 0.8, 0.2 below the top face (1): the shallowest way out is up.
            bool hit = caster.Cast(new SweepQuery(new Vector2(2f, 1.3f), new Vector2(2f, 0f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.StartedInside, Is.True);
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(k_Tolerance));
            Assert.That(h.Point.Y, Is.EqualTo(1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_BoxProbeOverlappingBoxMovingOut_IgnoresIt()
        {
            var world = new ReferenceWorld();
            world.AddBox(Vector2.Zero, new Vector2(10f, 2f), 0f);
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 1f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(2f, 1.3f), new Vector2(2.5f, 4f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_CapsuleInflatedTouchingPolygonMovingIn_ReportsStartedInside()
        {
            var world = new ReferenceWorld();
            world.AddPolygon(new[] { new Vector2(-1f, -1f), new Vector2(1f, -1f), new Vector2(0f, 0f) });
            var caster = new ReferenceCaster(world, ProbeShape.Capsule(new Vector2(0.4f, 1f)));

            // Capsule bottom cap centre (0, 0.3) is 0.3 above the apex; reach = 0.2 + inflation 0.15 covers it.
            bool hit = caster.Cast(new SweepQuery(new Vector2(0f, 0.6f), new Vector2(0f, -2f), 0.15f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.StartedInside, Is.True);
            Assert.That(Vector2.Distance(h.Point, Vector2.Zero), Is.LessThan(k_Tolerance));
        }

        [Test]
        public void Cast_RestingWithinRoundingOfSlopedGroundMovingIn_NeverPassesThrough()
        {
            // Ground y = 0.3·x + 37.3 as a chain with many vertices, far from the origin so positions carry rounding.
            var points = new Vector2[41];
            for (int i = 0; i < points.Length; i++)
            {
                float x = -100f + 5f * i;
                points[i] = new Vector2(x, 0.3f * x + 37.3f);
            }

            var world = new ReferenceWorld();
            world.AddEdgeChain(points);
            Vector2 up = Vector2.Normalize(new Vector2(-0.3f, 1f));
            ProbeShape[] probes = { ProbeShape.Circle(0.5f), ProbeShape.Capsule(new Vector2(1f, 2f)) };
            var random = new System.Random(12);
            foreach (ProbeShape probe in probes)
            {
                var caster = new ReferenceCaster(world, probe);
                for (int q = 0; q < 1000; q++)
                {
                    float x = -90f + 180f * (float)random.NextDouble();
                    float lift = 0.5f + (float)(random.NextDouble() - 0.5) * 4e-6f; // the rounding radius ± noise
                    Vector2 foot = new Vector2(x, 0.3f * x + 37.3f);
                    // The capsule's bottom cap centre sits 0.5 below its body centre.
                    Vector2 start = foot + lift * up + (probe.Kind == CastShape.Capsule ? new Vector2(0f, 0.5f) : Vector2.Zero);

                    bool hit = caster.Cast(new SweepQuery(start, start + new Vector2(0.2f, -3f), 0f, false), out CastHit h);

                    Assert.That(hit, Is.True, $"{probe.Kind} query {q}");
                    Assert.That(h.Fraction, Is.LessThan(1e-4f), $"{probe.Kind} query {q}");
                    Assert.That(Vector2.Dot(h.Normal, up), Is.GreaterThan(0.999f), $"{probe.Kind} query {q}");
                }
            }
        }

        [Test]
        public void Cast_BoxRestingWithinRoundingOfFlatGroundMovingIn_NeverPassesThrough()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-100f, 37.3f), new Vector2(-20f, 37.3f), new Vector2(30f, 37.3f), new Vector2(100f, 37.3f) });
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(0.8f, 1.7f)));
            var random = new System.Random(13);
            for (int q = 0; q < 1000; q++)
            {
                var start = new Vector2(-90f + 180f * (float)random.NextDouble(), 37.3f + 0.85f + (float)(random.NextDouble() - 0.5) * 8e-6f);

                bool hit = caster.Cast(new SweepQuery(start, start + new Vector2(-0.5f, -2f), 0f, false), out CastHit h);

                Assert.That(hit, Is.True, $"query {q}");
                Assert.That(h.Fraction, Is.LessThan(1e-4f), $"query {q}");
                Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(1e-5f), $"query {q}");
            }
        }

        [Test]
        public void Cast_ZeroLengthTouchingGround_ReportsStartedInside()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Capsule(new Vector2(0.5f, 2f)));
            var at = new Vector2(0f, 0.9f);

            bool hit = caster.Cast(new SweepQuery(at, at, 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.StartedInside, Is.True);
            Assert.That(h.Fraction, Is.EqualTo(0f));
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_ZeroLengthInAir_Misses()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Circle(0.5f));
            var at = new Vector2(0f, 0.6f);

            Assert.That(caster.Cast(new SweepQuery(at, at, 0f, false), out _), Is.False);
            Assert.That(caster.Cast(new SweepQuery(at, at, 0f, true), out _), Is.False);
        }

        [Test]
        public void Cast_ZeroLengthInflatedIntoReachConservative_ReportsOverlap()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Circle(0.5f));
            var at = new Vector2(0f, 0.6f);

            bool hit = caster.Cast(new SweepQuery(at, at, 0.2f, true), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.Fraction, Is.EqualTo(0f));
        }

        [Test]
        public void Cast_LeavingGroundConservative_StillReportsOverlap()
        {
            var caster = new ReferenceCaster(Ground(), ProbeShape.Circle(0.5f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 0.5f), new Vector2(2f, 3f), 0f, true), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.StartedInside, Is.True);
            Assert.That(h.Fraction, Is.EqualTo(0f));
        }
    }
}
