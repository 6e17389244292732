using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>The probe factories: stored dimensions and rejected input.</summary>
    public class ProbeShapeTests
    {
        [Test]
        public void Point_Default_HasNoSize()
        {
            ProbeShape p = ProbeShape.Point;

            Assert.That(p.Kind, Is.EqualTo(CastShape.Ray));
            Assert.That(p.Radius, Is.EqualTo(0f));
            Assert.That(p.Size, Is.EqualTo(Vector2.Zero));
            Assert.That(default(ProbeShape).Kind, Is.EqualTo(CastShape.Ray));
        }

        [Test]
        public void Circle_Radius_SizeIsDiameter()
        {
            ProbeShape c = ProbeShape.Circle(0.75f);

            Assert.That(c.Kind, Is.EqualTo(CastShape.Circle));
            Assert.That(c.Radius, Is.EqualTo(0.75f));
            Assert.That(c.Size, Is.EqualTo(new Vector2(1.5f, 1.5f)));
        }

        [Test]
        public void Capsule_Size_RadiusIsHalfWidth()
        {
            ProbeShape c = ProbeShape.Capsule(new Vector2(0.8f, 2f));

            Assert.That(c.Kind, Is.EqualTo(CastShape.Capsule));
            Assert.That(c.Radius, Is.EqualTo(0.4f));
            Assert.That(c.Size, Is.EqualTo(new Vector2(0.8f, 2f)));
        }

        [Test]
        public void Box_Size_KeepsSizeWithNoRounding()
        {
            ProbeShape b = ProbeShape.Box(new Vector2(1f, 2f));

            Assert.That(b.Kind, Is.EqualTo(CastShape.Box));
            Assert.That(b.Radius, Is.EqualTo(0f));
            Assert.That(b.Size, Is.EqualTo(new Vector2(1f, 2f)));
        }

        [Test]
        public void Factories_NegativeNonFiniteOrHuge_GiveInvalidProbesWithoutThrowing()
        {
            ProbeShape[] bad =
            {
                ProbeShape.Circle(-1f), ProbeShape.Circle(float.NaN), ProbeShape.Box(new Vector2(1f, -0.5f)),
                ProbeShape.Capsule(new Vector2(float.PositiveInfinity, 1f)), ProbeShape.Box(new Vector2(2e9f, 1f)),
            };
            foreach (ProbeShape probe in bad)
                Assert.That(probe.IsValid, Is.False, probe.Kind + " " + probe.Size);
            Assert.That(ProbeShape.Point.IsValid && ProbeShape.Circle(0f).IsValid && ProbeShape.Box(new Vector2(1e9f, 0f)).IsValid, Is.True);
        }

        [Test]
        public void Predict_InvalidProbe_IsUnsupportedAndCastsNothing()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-5f, 0f), new Vector2(5f, 0f) });
            var caster = new ReferenceCaster(world, ProbeShape.Circle(float.NaN));
            var launch = new LaunchState(new Vector2(0f, 3f), Vector2.Zero, new Vector2(0f, -9.81f));

            LandingResult result = LandingSolver.Predict(launch, PredictionSettings.Default, ref caster);

            Assert.That(caster.SupportsProbe, Is.False);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.UnsupportedProbe));
            Assert.That(result.CastCount, Is.EqualTo(0));
            Assert.That(caster.Cast(new SweepQuery(new Vector2(0f, 3f), new Vector2(0f, -3f), 0f, true), out _), Is.False);
        }

        [Test]
        public void Cast_CapsuleNoTallerThanWide_ActsAsCircleOfHalfWidth()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-5f, 0f), new Vector2(5f, 0f) });
            var caster = new ReferenceCaster(world, ProbeShape.Capsule(new Vector2(1f, 0.6f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(0f, 4f), new Vector2(0f, -4f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.CenterOfMass.Y, Is.EqualTo(0.5f).Within(1e-5f));
        }

        [Test]
        public void Cast_FlatBoxProbe_ActsAsSegment()
        {
            var world = new ReferenceWorld();
            world.AddCircle(Vector2.Zero, 1f);
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(4f, 0f)));

            // A horizontal segment 4 wide falling onto the circle's top.
            bool hit = caster.Cast(new SweepQuery(new Vector2(0.5f, 5f), new Vector2(0.5f, -5f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(h.CenterOfMass.Y, Is.EqualTo(1f).Within(1e-5f));
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(1e-5f));
        }
    }
}
