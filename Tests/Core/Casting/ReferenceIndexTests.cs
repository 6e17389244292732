using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>
    /// The spatial index must not change answers: random queries over a random 10 000-segment terrain (plus circles) agree with
    /// a brute-force scan written here (ray/segment and ray/circle, or disc/segment), in double precision.
    /// </summary>
    public class ReferenceIndexTests
    {
        private const int k_Segments = 10_000;
        private const int k_Queries = 400;
        private const float k_PointTolerance = 1e-3f; // world units over a terrain 1000 wide

        private Vector2[] m_Terrain;
        private Vector2[] m_Circles;
        private ReferenceWorld m_World;

        [OneTimeSetUp]
        public void BuildTerrain()
        {
            var random = new Random(20240611);
            m_Terrain = new Vector2[k_Segments + 1];
            float y = 0f;
            for (int i = 0; i <= k_Segments; i++)
            {
                y = Math.Clamp(y + (float)(random.NextDouble() - 0.5) * 0.6f, -15f, 15f);
                m_Terrain[i] = new Vector2(i * 0.1f, y);
            }

            m_Circles = new Vector2[200];
            for (int i = 0; i < m_Circles.Length; i++)
            {
                m_Circles[i] = new Vector2((float)random.NextDouble() * 1000f, 20f + (float)random.NextDouble() * 10f);
            }

            m_World = new ReferenceWorld();
            m_World.AddEdgeChain(m_Terrain);
            for (int i = 0; i < m_Circles.Length; i++)
            {
                m_World.AddCircle(m_Circles[i], 0.75f);
            }
        }

        [Test]
        public void Cast_PointProbeRandomQueries_MatchesBruteForce()
        {
            var random = new Random(7);
            var caster = new ReferenceCaster(m_World, ProbeShape.Point);
            int hits = 0;
            for (int q = 0; q < k_Queries; q++)
            {
                Vector2 s, e;
                do
                {
                    RandomSweep(random, out s, out e);
                }
                while (Clearance(s) < 0.01); // the brute force knows nothing of sweeps that start inside

                double expected = BruteForceRay(s, e - s, out int expectedId);
                if (Math.Abs(expected - 1.0) < 1e-5)
                {
                    continue; // ends on a surface: hit or miss is decided by rounding
                }

                bool hit = caster.Cast(new SweepQuery(s, e, 0f, false), out CastHit h);
                bool expectedHit = expected <= 1.0;
                Assert.That(hit, Is.EqualTo(expectedHit), $"query {q}: {s} → {e}");
                if (hit)
                {
                    hits++;
                    Vector2 expectedPoint = s + (float)expected * (e - s);
                    Assert.That(Vector2.Distance(h.Point, expectedPoint), Is.LessThan(k_PointTolerance), $"query {q}");
                    Assert.That(h.SurfaceId, Is.EqualTo(expectedId), $"query {q}");
                }
            }

            Assert.That(hits, Is.GreaterThan(k_Queries / 5), "too few hits to test the index");
        }

        [Test]
        public void Cast_CircleProbeRandomQueries_MatchesBruteForce()
        {
            const float radius = 0.4f;
            var random = new Random(11);
            var caster = new ReferenceCaster(m_World, ProbeShape.Circle(radius));
            int hits = 0;
            for (int q = 0; q < k_Queries; q++)
            {
                Vector2 s, e;
                do
                {
                    RandomSweep(random, out s, out e);
                }
                while (Clearance(s) < radius + 0.01);

                double expected = double.NaN;
                int expectedId = 0;
                for (int i = 0; i < k_Segments; i++)
                {
                    expected = Keep(expected, CastGeometry.DiscSegment(s, e - s, radius, m_Terrain[i], m_Terrain[i + 1]), 1, ref expectedId);
                }

                for (int i = 0; i < m_Circles.Length; i++)
                {
                    expected = Keep(expected, CastGeometry.RayCircle(s, e - s, m_Circles[i], 0.75 + radius), i + 2, ref expectedId);
                }

                if (Math.Abs(expected - 1.0) < 1e-5)
                {
                    continue;
                }

                bool hit = caster.Cast(new SweepQuery(s, e, 0f, false), out CastHit h);
                bool expectedHit = expected <= 1.0;
                Assert.That(hit, Is.EqualTo(expectedHit), $"query {q}: {s} → {e}");
                if (hit)
                {
                    hits++;
                    Vector2 expectedCentroid = s + (float)expected * (e - s);
                    Assert.That(Vector2.Distance(h.CenterOfMass, expectedCentroid), Is.LessThan(k_PointTolerance), $"query {q}");
                    Assert.That(h.SurfaceId, Is.EqualTo(expectedId), $"query {q}");
                }
            }

            Assert.That(hits, Is.GreaterThan(k_Queries / 5), "too few hits to test the index");
        }

        // Mostly short sweeps through the terrain band, some long ones across it.
        private static void RandomSweep(Random random, out Vector2 s, out Vector2 e)
        {
            s = new Vector2((float)(random.NextDouble() * 1040.0 - 20.0), (float)(random.NextDouble() * 60.0 - 25.0));
            double angle = random.NextDouble() * 2.0 * Math.PI;
            double length = random.NextDouble() < 0.8 ? 1.0 + random.NextDouble() * 30.0 : 100.0 + random.NextDouble() * 400.0;
            e = s + new Vector2((float)(Math.Cos(angle) * length), (float)(Math.Sin(angle) * length));
        }

        private double BruteForceRay(Vector2 s, Vector2 d, out int id)
        {
            double best = double.NaN;
            id = 0;
            for (int i = 0; i < k_Segments; i++)
            {
                best = Keep(best, CastGeometry.RaySegment(s, d, m_Terrain[i], m_Terrain[i + 1]), 1, ref id);
            }

            for (int i = 0; i < m_Circles.Length; i++)
            {
                best = Keep(best, CastGeometry.RayCircle(s, d, m_Circles[i], 0.75), i + 2, ref id);
            }

            return double.IsNaN(best) ? double.PositiveInfinity : best;
        }

        private static double Keep(double best, double t, int candidateId, ref int id)
        {
            if (!double.IsNaN(t) && (double.IsNaN(best) || t < best))
            {
                id = candidateId;
                return t;
            }

            return best;
        }

        // Distance from p to the nearest terrain segment or circle surface.
        private double Clearance(Vector2 p)
        {
            double best = double.PositiveInfinity;
            for (int i = 0; i < k_Segments; i++)
            {
                Vector2 a = m_Terrain[i], ab = m_Terrain[i + 1] - a;
                double u = Math.Clamp(Vector2.Dot(p - a, ab) / (double)ab.LengthSquared(), 0.0, 1.0);
                best = Math.Min(best, Vector2.Distance(p, a + (float)u * ab));
            }

            for (int i = 0; i < m_Circles.Length; i++)
            {
                best = Math.Min(best, Vector2.Distance(p, m_Circles[i]) - 0.75);
            }

            return best;
        }
    }
}
