using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>
    /// Precision target: in a scene of size ~100 the contact is within 1e-5 world units of the double-precision answer,
    /// for sweeps that cross the surface at a fair angle (near-grazing crossings are ill-conditioned in any float code).
    /// </summary>
    public class ReferenceCasterPrecisionTests
    {
        private const double k_Tolerance = 1e-5;

        [Test]
        public void Cast_RandomSegmentsInSceneOfSize100_ContactWithin1e5OfDoubleAnswer()
        {
            var random = new Random(99);
            int checkedHits = 0;
            double worst = 0.0;
            for (int q = 0; q < 3000; q++)
            {
                var a = new Vector2(Uniform(random, -100f, 100f), Uniform(random, -100f, 100f));
                Vector2 b = a + new Vector2(Uniform(random, -10f, 10f), Uniform(random, -10f, 10f));
                Vector2 aim = a + (float)random.NextDouble() * (b - a);
                Vector2 s = aim + new Vector2(Uniform(random, -30f, 30f), Uniform(random, -30f, 30f));
                Vector2 e = s + 2f * (aim - s);
                float radius = q % 2 == 0 ? 0f : Uniform(random, 0.05f, 1f);
                Vector2 ab = Vector2.Normalize(b - a), se = Vector2.Normalize(e - s);
                if (Math.Abs(ab.X * se.Y - ab.Y * se.X) < 0.3f || Distance(s, a, b) <= radius + 1e-3)
                {
                    continue; // shallow crossing, or starting in contact (the double answer below knows neither)
                }

                double t = radius == 0f ? CastGeometry.RaySegment(s, e - s, a, b) : CastGeometry.DiscSegment(s, e - s, radius, a, b);
                var world = new ReferenceWorld();
                world.AddEdgeChain(new[] { a, b });
                var caster = new ReferenceCaster(world, radius == 0f ? ProbeShape.Point : ProbeShape.Circle(radius));

                bool hit = caster.Cast(new SweepQuery(s, e, 0f, false), out CastHit h);

                Assert.That(hit, Is.EqualTo(!double.IsNaN(t) && t <= 1.0), $"case {q}");
                if (hit)
                {
                    double ex = s.X + t * ((double)e.X - s.X) - h.CenterOfMass.X, ey = s.Y + t * ((double)e.Y - s.Y) - h.CenterOfMass.Y;
                    worst = Math.Max(worst, Math.Sqrt(ex * ex + ey * ey));
                    checkedHits++;
                }
            }

            Assert.That(checkedHits, Is.GreaterThan(1000));
            Assert.That(worst, Is.LessThan(k_Tolerance));
        }

        private static float Uniform(Random random, float lo, float hi) => lo + (float)random.NextDouble() * (hi - lo);

        private static double Distance(Vector2 p, Vector2 a, Vector2 b)
        {
            Vector2 ab = b - a;
            double u = Math.Clamp(Vector2.Dot(p - a, ab) / (double)ab.LengthSquared(), 0.0, 1.0);
            return Vector2.Distance(p, a + (float)u * ab);
        }
    }
}
