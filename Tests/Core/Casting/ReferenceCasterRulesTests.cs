using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>Exact-mode rules: back faces, one-sided chains, thin platforms, misses, nearest of several, surface ids.</summary>
    public class ReferenceCasterRulesTests
    {
        private const float k_Tolerance = 1e-5f;

        private static readonly Vector2[] s_GroundRight = { new Vector2(-5f, 0f), new Vector2(5f, 0f) };
        private static readonly Vector2[] s_GroundLeft = { new Vector2(5f, 0f), new Vector2(-5f, 0f) };

        [Test]
        public void Cast_RayLeavingBoxFromInside_IgnoresBackFace()
        {
            var world = new ReferenceWorld();
            world.AddBox(Vector2.Zero, new Vector2(4f, 2f), 0f);
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            // From just below the top face, upward: it exits through the top face, which faces along the motion.
            bool hit = caster.Cast(new SweepQuery(new Vector2(0.5f, 0.9f), new Vector2(0.5f, 5f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_CircleLeavingCircleFromInside_IgnoresBackFace()
        {
            var world = new ReferenceWorld();
            world.AddCircle(Vector2.Zero, 2f);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.5f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 0f), new Vector2(6f, 0f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_OneSidedGroundFromAbove_HitsFrontWithUpNormal()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight, twoSided: false);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.25f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 2f), new Vector2(1f, -2f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.Fraction, Is.EqualTo((2f - 0.25f) / 4f).Within(k_Tolerance));
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_OneSidedGroundFromBelow_PassesThrough()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight, twoSided: false);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.25f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, -2f), new Vector2(1f, 2f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_OneSidedChainListedLeftwardFromBelow_HitsWithDownNormal()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundLeft, twoSided: false);
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, -2f), new Vector2(1f, 2f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.Fraction, Is.EqualTo(0.5f).Within(k_Tolerance));
            Assert.That(h.Normal.Y, Is.EqualTo(-1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_OneSidedChainListedLeftwardFromAbove_PassesThrough()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundLeft, twoSided: false);
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, 2f), new Vector2(1f, -2f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_TwoSidedChainFromBelow_HitsWithDownNormal()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight);
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 0.5f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, -2f), new Vector2(1f, 2f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.Fraction, Is.EqualTo((2f - 0.25f) / 4f).Within(k_Tolerance));
            Assert.That(h.Normal.Y, Is.EqualTo(-1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_OneSidedPlatformWhileJumpingThroughWithCapsule_Misses()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight, twoSided: false);
            var caster = new ReferenceCaster(world, ProbeShape.Capsule(new Vector2(0.5f, 2f)));

            // Starts with the capsule's head already through the platform, still rising.
            bool hit = caster.Cast(new SweepQuery(new Vector2(0f, -0.2f), new Vector2(0f, 3f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_OneSidedFromBelowConservative_ReportsIt()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight, twoSided: false);
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            bool hit = caster.Cast(new SweepQuery(new Vector2(1f, -2f), new Vector2(1f, 2f), 0f, true), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.Fraction, Is.EqualTo(0.5f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_FastProbeOverThinPlatform_HitsItsTop()
        {
            var world = new ReferenceWorld();
            world.AddBox(new Vector2(0f, 0f), new Vector2(2f, 0.002f), 0f);
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            // 200 units in one sweep across a platform 0.002 thick: no tunnelling.
            bool hit = caster.Cast(new SweepQuery(new Vector2(0.3f, 100f), new Vector2(0.3f, -100f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.CenterOfMass.Y, Is.EqualTo(0.001f).Within(1e-4f));
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_ThinPolygonPlatformWithBoxProbe_HitsItsTop()
        {
            var world = new ReferenceWorld();
            world.AddPolygon(new[] { new Vector2(-1f, 0f), new Vector2(1f, 0f), new Vector2(1f, 0.001f), new Vector2(-1f, 0.001f) });
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(0.5f, 1f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(0.9f, 50f), new Vector2(0.9f, -50f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.CenterOfMass.Y, Is.EqualTo(0.501f).Within(1e-4f));
        }

        [Test]
        public void Cast_RayPassingBesideCircle_Misses()
        {
            var world = new ReferenceWorld();
            world.AddCircle(Vector2.Zero, 1f);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.5f));

            // The line y = 1.6 stays 0.1 beyond the reach 1 + 0.5.
            bool hit = caster.Cast(new SweepQuery(new Vector2(-5f, 1.6f), new Vector2(5f, 1.6f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_SweepEndingAboveGround_Misses()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.5f));

            bool hit = caster.Cast(new SweepQuery(new Vector2(0f, 3f), new Vector2(0f, 0.51f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_SweepEndingExactlyAtContact_HitsAtFractionOne()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight);
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 1f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(0f, 3f), new Vector2(0f, 0.5f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.Fraction, Is.EqualTo(1f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_StackedPlatforms_ReportsNearestWithItsId()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_GroundRight);
            int upper = world.AddBox(new Vector2(0f, 2f), new Vector2(3f, 0.5f), 0f);
            world.AddCircle(new Vector2(0f, -3f), 1f);
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            bool hit = caster.Cast(new SweepQuery(new Vector2(0f, 10f), new Vector2(0f, -10f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.SurfaceId, Is.EqualTo(upper));
            Assert.That(h.Point.Y, Is.EqualTo(2.25f).Within(k_Tolerance));
        }

        [Test]
        public void Cast_BoxProbeGrazingAlongGround_IsNotAHit()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-5f, 0f), new Vector2(0f, 0f), new Vector2(5f, 0f) });
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 1f)));

            // Resting exactly on the ground and sliding sideways: the motion never goes into the surface.
            bool hit = caster.Cast(new SweepQuery(new Vector2(-2f, 0.5f), new Vector2(2f, 0.5f), 0f, false), out _);

            Assert.That(hit, Is.False);
        }

        [Test]
        public void Cast_BoxProbeIntoWall_HitsSideWithHorizontalNormal()
        {
            var world = new ReferenceWorld();
            world.AddBox(new Vector2(5f, 0f), new Vector2(2f, 10f), 0f);
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 2f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(0f, 0f), new Vector2(8f, 0f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.CenterOfMass.X, Is.EqualTo(3.5f).Within(k_Tolerance));
            Assert.That(h.Normal.X, Is.EqualTo(-1f).Within(k_Tolerance));
            Assert.That(Vector2.Distance(h.Point, new Vector2(4f, 0f)), Is.LessThan(k_Tolerance));
        }
    }
}
