using System;
using System.Collections.Generic;
using System.Numerics;
using System.Threading;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>Bad input, default casters, allocation-free casting and concurrent readers.</summary>
    public class ReferenceCasterRobustnessTests
    {
        private static ReferenceWorld MixedWorld()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-50f, 0f), new Vector2(0f, -1f), new Vector2(50f, 0f) });
            world.AddCircle(new Vector2(3f, 4f), 1f);
            world.AddBox(new Vector2(-4f, 3f), new Vector2(2f, 1f), 20f);
            world.AddPolygon(new[] { new Vector2(8f, 2f), new Vector2(10f, 2f), new Vector2(9f, 4f) });
            return world;
        }

        private static IEnumerable<TestCaseData> BadQueries()
        {
            var ok = new Vector2(0f, 5f);
            var down = new Vector2(0f, -5f);
            yield return new TestCaseData(new Vector2(float.NaN, 5f), down, 0f).SetName("Cast_NaNStart_ReturnsFalse");
            yield return new TestCaseData(ok, new Vector2(0f, float.NegativeInfinity), 0f).SetName("Cast_InfiniteEnd_ReturnsFalse");
            yield return new TestCaseData(ok, down, float.NaN).SetName("Cast_NaNInflation_ReturnsFalse");
            yield return new TestCaseData(ok, down, float.PositiveInfinity).SetName("Cast_InfiniteInflation_ReturnsFalse");
            yield return new TestCaseData(new Vector2(0f, 1e30f), new Vector2(0f, -1e30f), 0f).SetName("Cast_HugeCoordinates_ReturnsFalse");
            yield return new TestCaseData(ok, down, 1e20f).SetName("Cast_HugeInflation_ReturnsFalse");
            yield return new TestCaseData(new Vector2(float.MaxValue, 0f), new Vector2(-float.MaxValue, 0f), 0f).SetName("Cast_MaxValueSweep_ReturnsFalse");
        }

        [TestCaseSource(nameof(BadQueries))]
        public void Cast_NonFiniteOrHugeInput_ReturnsFalseWithoutThrowing(Vector2 start, Vector2 end, float inflation)
        {
            ReferenceWorld world = MixedWorld();
            ProbeShape[] probes = { ProbeShape.Point, ProbeShape.Circle(0.5f), ProbeShape.Box(Vector2.One), ProbeShape.Capsule(new Vector2(0.5f, 2f)) };
            foreach (ProbeShape probe in probes)
            {
                var caster = new ReferenceCaster(world, probe);
                bool exact = caster.Cast(new SweepQuery(start, end, inflation, false), out _);
                bool conservative = caster.Cast(new SweepQuery(start, end, inflation, true), out _);
                Assert.That(exact || conservative, Is.False, probe.Kind.ToString());
            }
        }

        [Test]
        public void Cast_LargeButAcceptedCoordinates_GivesFiniteHit()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-1e8f, 0f), new Vector2(1e8f, 0f) });
            var caster = new ReferenceCaster(world, ProbeShape.Box(new Vector2(1f, 1f)));

            bool hit = caster.Cast(new SweepQuery(new Vector2(5e7f, 9e8f), new Vector2(5e7f, -9e8f), 0f, false), out CastHit h);

            Assert.That(hit, Is.True);
            Assert.That(FiniteMath.IsFinite(h.Point) && FiniteMath.IsFinite(h.CenterOfMass) && FiniteMath.IsFinite(h.Normal), Is.True);
            Assert.That(h.Fraction, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(h.Normal.Y, Is.EqualTo(1f).Within(1e-6f));
        }

        [Test]
        public void Cast_NegativeInflation_BehavesAsZero()
        {
            var caster = new ReferenceCaster(MixedWorld(), ProbeShape.Circle(0.5f));
            var s = new Vector2(3.2f, 9f);
            var e = new Vector2(3.2f, 0f);

            caster.Cast(new SweepQuery(s, e, 0f, false), out CastHit zero);
            bool hit = caster.Cast(new SweepQuery(s, e, -0.3f, false), out CastHit negative);

            Assert.That(hit, Is.True);
            Assert.That(negative.Fraction, Is.EqualTo(zero.Fraction));
        }

        [Test]
        public void Cast_DefaultCaster_UnsupportedAndMisses()
        {
            var caster = default(ReferenceCaster);

            Assert.That(caster.SupportsProbe, Is.False);
            Assert.That(caster.Cast(new SweepQuery(Vector2.Zero, Vector2.One, 0f, false), out _), Is.False);
        }

        [Test]
        public void Cast_EmptyWorld_Misses()
        {
            var caster = new ReferenceCaster(new ReferenceWorld(), ProbeShape.Circle(1f));

            Assert.That(caster.Cast(new SweepQuery(Vector2.Zero, new Vector2(0f, -10f), 1f, true), out _), Is.False);
        }

        [Test]
        public void SupportsProbe_EveryProbeKind_IsTrue()
        {
            var world = new ReferenceWorld();
            ProbeShape[] probes = { ProbeShape.Point, ProbeShape.Circle(0.5f), ProbeShape.Box(Vector2.One), ProbeShape.Capsule(new Vector2(0.5f, 2f)) };
            foreach (ProbeShape probe in probes)
            {
                Assert.That(new ReferenceCaster(world, probe).SupportsProbe, Is.True, probe.Kind.ToString());
            }
        }

        [Test]
        public void Constructor_NullWorld_Throws()
        {
            Assert.That(() => new ReferenceCaster(null, ProbeShape.Point), Throws.InstanceOf<ArgumentNullException>());
        }

        [Test]
        public void Cast_ManyQueriesAfterFirst_AllocatesNothing()
        {
            var caster = new ReferenceCaster(MixedWorld(), ProbeShape.Capsule(new Vector2(0.6f, 1.8f)));
            caster.Cast(new SweepQuery(new Vector2(0f, 9f), new Vector2(0f, 8f), 0f, false), out _); // builds the index

            long before = GC.GetAllocatedBytesForCurrentThread();
            int hits = 0;
            for (int i = 0; i < 2000; i++)
            {
                var s = new Vector2(-20f + i * 0.02f, 8f);
                hits += caster.Cast(new SweepQuery(s, s + new Vector2(1f, -12f), 0.05f, (i & 1) == 0), out _) ? 1 : 0;
            }

            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

            Assert.That(hits, Is.GreaterThan(1000));
            Assert.That(allocated, Is.EqualTo(0L));
        }

        [Test]
        public void Cast_ConcurrentReadersOnFreshWorld_AgreeWithSequentialAnswers()
        {
            const int queries = 500;
            var random = new Random(3);
            var starts = new Vector2[queries];
            var ends = new Vector2[queries];
            for (int i = 0; i < queries; i++)
            {
                starts[i] = new Vector2((float)random.NextDouble() * 30f - 15f, (float)random.NextDouble() * 10f);
                ends[i] = starts[i] + new Vector2((float)random.NextDouble() * 4f - 2f, -(float)random.NextDouble() * 12f);
            }

            ReferenceWorld world = MixedWorld(); // its index is built by whichever thread casts first
            var results = new CastHit[4, queries];
            var threads = new Thread[4];
            for (int t = 0; t < threads.Length; t++)
            {
                int slot = t;
                threads[t] = new Thread(() =>
                {
                    var caster = new ReferenceCaster(world, ProbeShape.Circle(0.3f));
                    for (int i = 0; i < queries; i++)
                    {
                        caster.Cast(new SweepQuery(starts[i], ends[i], 0f, false), out results[slot, i]);
                    }
                });
                threads[t].Start();
            }

            foreach (Thread thread in threads)
            {
                thread.Join();
            }

            var sequential = new ReferenceCaster(world, ProbeShape.Circle(0.3f));
            for (int i = 0; i < queries; i++)
            {
                sequential.Cast(new SweepQuery(starts[i], ends[i], 0f, false), out CastHit expected);
                for (int t = 0; t < threads.Length; t++)
                {
                    Assert.That(results[t, i].Fraction, Is.EqualTo(expected.Fraction), $"thread {t} query {i}");
                    Assert.That(results[t, i].SurfaceId, Is.EqualTo(expected.SurfaceId), $"thread {t} query {i}");
                }
            }
        }
    }
}
