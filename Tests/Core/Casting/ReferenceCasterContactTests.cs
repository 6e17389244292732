using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>
    /// Random sweeps of every probe kind through a random world of every shape kind, checked against an independent
    /// separating-axis distance (<see cref="ConvexProxy"/>): at a reported contact the probe just touches the reported shape
    /// and the point lies on both surfaces; before it (and along a missed sweep) no shape is penetrated.
    /// </summary>
    public class ReferenceCasterContactTests
    {
        private const double k_Touch = 2e-4; // world units, scene ~60 wide
        private const int k_Samples = 24;

        private readonly List<ConvexProxy> m_Shapes = new List<ConvexProxy>();
        private ReferenceWorld m_World;

        [OneTimeSetUp]
        public void BuildWorld()
        {
            var random = new Random(515);
            m_World = new ReferenceWorld();
            for (int i = 0; i < 40; i++)
            {
                var c = new Vector2(Uniform(random, 0f, 60f), Uniform(random, 0f, 30f));
                switch (i % 4)
                {
                    case 0:
                    {
                        Vector2 b = c + new Vector2(Uniform(random, -4f, 4f), Uniform(random, -4f, 4f));
                        m_World.AddEdgeChain(new[] { c, b });
                        m_Shapes.Add(new ConvexProxy(0.0, c, b));
                        break;
                    }

                    case 1:
                    {
                        float r = Uniform(random, 0.3f, 2f);
                        m_World.AddCircle(c, r);
                        m_Shapes.Add(new ConvexProxy(r, c));
                        break;
                    }

                    case 2:
                    {
                        var size = new Vector2(Uniform(random, 0.3f, 4f), Uniform(random, 0.3f, 3f));
                        float angle = Uniform(random, -180f, 180f);
                        m_World.AddBox(c, size, angle);
                        m_Shapes.Add(ConvexProxy.Box(c, size, angle));
                        break;
                    }

                    default:
                    {
                        int n = 3 + random.Next(6);
                        var p = new Vector2[n];
                        double phase = random.NextDouble() * 6.0, radius = Uniform(random, 0.5f, 2.5f);
                        for (int k = 0; k < n; k++)
                        {
                            double a = phase - 2.0 * Math.PI * k / n; // clockwise on purpose
                            p[k] = c + new Vector2((float)(Math.Cos(a) * radius * 1.3), (float)(Math.Sin(a) * radius));
                        }

                        m_World.AddPolygon(p);
                        m_Shapes.Add(new ConvexProxy(0.0, p));
                        break;
                    }
                }
            }
        }

        private static IEnumerable<TestCaseData> Probes()
        {
            yield return new TestCaseData(ProbeShape.Point).SetName("Cast_RandomPointSweeps_TouchesWithoutPenetrating");
            yield return new TestCaseData(ProbeShape.Circle(0.45f)).SetName("Cast_RandomCircleSweeps_TouchesWithoutPenetrating");
            yield return new TestCaseData(ProbeShape.Box(new Vector2(0.9f, 1.4f))).SetName("Cast_RandomBoxSweeps_TouchesWithoutPenetrating");
            yield return new TestCaseData(ProbeShape.Capsule(new Vector2(0.7f, 1.9f))).SetName("Cast_RandomCapsuleSweeps_TouchesWithoutPenetrating");
        }

        [TestCaseSource(nameof(Probes))]
        public void Cast_RandomSweeps_TouchAndNeverPenetrate(ProbeShape probe)
        {
            var random = new Random(probe.Kind.GetHashCode() + 31);
            var caster = new ReferenceCaster(m_World, probe);
            int hits = 0, misses = 0;
            for (int q = 0; q < 600; q++)
            {
                float inflation = q % 2 == 0 ? 0f : Uniform(random, 0.01f, 0.3f);
                var s = new Vector2(Uniform(random, -5f, 65f), Uniform(random, -5f, 35f));
                if (MinGap(probe, s, inflation) < 0.01)
                {
                    continue;
                }

                Vector2 e = s + new Vector2(Uniform(random, -15f, 15f), Uniform(random, -15f, 15f));
                Vector2 d = e - s;
                bool hit = caster.Cast(new SweepQuery(s, e, inflation, false), out CastHit h);
                float clear = hit ? h.Fraction : 1f;
                for (int k = 0; k <= k_Samples; k++)
                {
                    Vector2 c = s + (clear * k / k_Samples) * d;
                    Assert.That(MinGap(probe, c, inflation), Is.GreaterThan(-k_Touch), $"query {q}: penetrates before the reported contact");
                }

                if (!hit)
                {
                    misses++;
                    continue;
                }

                hits++;
                ConvexProxy shape = m_Shapes[h.SurfaceId - 1];
                ConvexProxy body = ConvexProxy.Probe(probe, h.CenterOfMass, inflation);
                Assert.That(h.StartedInside, Is.False, $"query {q}");
                Assert.That(Math.Abs(ConvexProxy.Gap(body, shape)), Is.LessThan(k_Touch), $"query {q}: not touching at the contact");
                Assert.That(shape.SurfaceDistance(h.Point), Is.LessThan(k_Touch), $"query {q}: point off the surface");
                Assert.That(body.SurfaceDistance(h.Point), Is.LessThan(k_Touch), $"query {q}: point off the probe");
                Assert.That(h.Normal.Length(), Is.EqualTo(1f).Within(1e-5f));
                Assert.That(Vector2.Dot(h.Normal, d), Is.LessThan(0f), $"query {q}: normal does not oppose the motion");
                Assert.That(Vector2.Distance(h.CenterOfMass, s + h.Fraction * d), Is.LessThan(1e-4f), $"query {q}: centroid off the sweep");
            }

            Assert.That(hits, Is.GreaterThan(100));
            Assert.That(misses, Is.GreaterThan(50));
        }

        private double MinGap(ProbeShape probe, Vector2 centre, float inflation)
        {
            ConvexProxy body = ConvexProxy.Probe(probe, centre, inflation);
            double best = double.PositiveInfinity;
            foreach (ConvexProxy shape in m_Shapes)
            {
                best = Math.Min(best, ConvexProxy.Gap(body, shape));
            }

            return best;
        }

        private static float Uniform(Random random, float lo, float hi) => lo + (float)random.NextDouble() * (hi - lo);
    }
}
