using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>
    /// Centimetre segments under probes a hundred times larger, where a conservative sweep may stand for a whole run of
    /// segments by its bounding disc. Checked against distances computed here in double, not by the caster: a conservative
    /// hit is never later than the inflated probe first touches the terrain, a miss only when the probe stays clear by more
    /// than a tenth of its reach (the most the disc rule may grow it), and the fixed-step search over such terrain lands in
    /// the step of casting every step.
    /// </summary>
    public class ReferenceCasterTinySegmentTests
    {
        const int k_Segments = 1200;
        const float k_SegmentLength = 0.01f;

        static readonly Vector2[] s_Terrain = BuildTerrain();

        static Vector2[] BuildTerrain()
        {
            var points = new Vector2[k_Segments + 1];
            for (int i = 0; i < points.Length; i++)
                points[i] = new Vector2(i * k_SegmentLength, Ground(i * k_SegmentLength));
            return points;
        }

        static float Ground(float x) => 0.4f * (float)Math.Sin(0.9 * x) + 0.15f * (float)Math.Sin(3.1 * x);

        static ReferenceWorld BuildWorld()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(s_Terrain, twoSided: false);
            return world;
        }

        [Test]
        public void Conservative_TinySegments_NeverLaterThanTouchAndMissesOnlyWhenClear()
        {
            const int seed = 20261218;
            var random = new Random(seed);
            ReferenceWorld world = BuildWorld();
            int touching = 0, clear = 0, misses = 0;
            for (int q = 0; q < 300; q++)
            {
                bool capsule = q % 2 == 0;
                float width = Uniform(random, 0.3f, 1f);
                float height = Uniform(random, 0.7f, 2f);
                float radius = capsule ? 0.5f * width : Uniform(random, 0.2f, 1f);
                float core = capsule ? Math.Max(0f, 0.5f * height - radius) : 0f; // half-length of the capsule's inner segment (none: a circle)
                var probe = capsule ? ProbeShape.Capsule(new Vector2(width, height)) : ProbeShape.Circle(radius);
                var caster = new ReferenceCaster(world, probe);

                float x = Uniform(random, 2f, 10f);
                var start = new Vector2(x, Ground(x) + core + radius + Uniform(random, 0.05f, 2.5f));
                var end = start + new Vector2(Uniform(random, -2f, 2f), Uniform(random, -3f, 1f));
                float inflation = Uniform(random, 0f, 0.5f);
                float reach = radius + inflation;
                float reachMax = core + radius + inflation; // the probe's largest half-extent, inflated

                bool hit = caster.Cast(new SweepQuery(start, end, inflation, true), out CastHit conservative);
                if (!hit)
                    misses++;

                // The probe's core against every segment, at 401 points of the chord, in double.
                const int samples = 400;
                double firstTouch = double.PositiveInfinity, nearest = double.PositiveInfinity;
                for (int k = 0; k <= samples; k++)
                {
                    double t = (double)k / samples;
                    double cx = start.X + t * (end.X - start.X), cy = start.Y + t * (end.Y - start.Y);
                    double distance = TerrainDistance(cx, cy - core, cx, cy + core);
                    nearest = Math.Min(nearest, distance);
                    if (distance < reach - 1e-4 && double.IsPositiveInfinity(firstTouch))
                        firstTouch = t;
                }

                string where = $"seed {seed}, query {q} ({(capsule ? "capsule" : "circle")} {width}×{height} r {radius}, {start} → {end}, inflation {inflation})";
                if (!double.IsPositiveInfinity(firstTouch))
                {
                    touching++;
                    Assert.That(hit, Is.True, $"{where}: the inflated probe touches at {firstTouch} but the conservative sweep missed");
                    Assert.That(conservative.Fraction, Is.LessThanOrEqualTo(firstTouch + 1e-5), $"{where}: conservative fraction later than the touch");
                }

                // Between two samples the core moves at most half their spacing from the nearer one.
                double halfSpacing = 0.5 * Vector2.Distance(start, end) / samples;
                if (nearest - halfSpacing > reach + 0.1 * reachMax + 1e-3)
                {
                    clear++;
                    Assert.That(hit, Is.False, $"{where}: clear by {nearest - reach} but the conservative sweep hit at {conservative.Fraction}");
                }
            }

            Assert.That(touching, Is.GreaterThan(60), "enough sweeps that touch");
            Assert.That(clear, Is.GreaterThan(30), "enough sweeps that stay clear");
            Assert.That(misses, Is.GreaterThanOrEqualTo(clear));
        }

        [Test]
        public void FixedStep_TinySegmentsCapsule_LandsInTheStepOfCastingEveryStep()
        {
            const int seed = 1218;
            var random = new Random(seed);
            ReferenceWorld world = BuildWorld();
            var settings = PredictionSettings.Default;
            settings.Model = MotionModel.FixedStep;
            settings.FixedDeltaTime = 0.02f;
            settings.ContactOffset = 0.01f;
            var probe = ProbeShape.Capsule(new Vector2(0.5f, 1f));
            int landed = 0;
            for (int i = 0; i < 60; i++)
            {
                float x = Uniform(random, 3f, 9f);
                var launch = new LaunchState(new Vector2(x, Ground(x) + 0.5f + Uniform(random, 0.05f, 0.6f)),
                    new Vector2(Uniform(random, -2.5f, 2.5f), Uniform(random, 0.5f, 5f)), new Vector2(0f, -9.81f));

                var perStep = new ReferenceCaster(world, probe);
                int step = PerStepLoop.FirstContact(ref perStep, launch, settings, out CastHit expected, out _);
                var caster = new ReferenceCaster(world, probe);
                LandingResult result = LandingSolver.Predict(launch, settings, ref caster);

                string where = $"seed {seed}, launch {i} ({launch.Position}, {launch.Velocity})";
                Assert.That(result.Step, Is.EqualTo(step), where);
                if (step == 0)
                    continue;
                landed++;
                Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed), where);
                Assert.That(Vector2.Distance(result.CenterOfMass, expected.CenterOfMass), Is.LessThan(0.02f), where);
            }

            Assert.That(landed, Is.GreaterThan(50));
        }

        // Distance from segment pq to the terrain polyline, in double (0 where they cross).
        static double TerrainDistance(double px, double py, double qx, double qy)
        {
            double best = double.PositiveInfinity;
            for (int i = 0; i < k_Segments; i++)
            {
                Vector2 a = s_Terrain[i], b = s_Terrain[i + 1];
                if (Math.Max(a.X, b.X) < Math.Min(px, qx) - 3.0 || Math.Min(a.X, b.X) > Math.Max(px, qx) + 3.0)
                    continue; // farther than any reach here
                best = Math.Min(best, SegmentDistance(px, py, qx, qy, a.X, a.Y, b.X, b.Y));
            }
            return best;
        }

        static double SegmentDistance(double px, double py, double qx, double qy, double ax, double ay, double bx, double by)
        {
            if (Crosses(px, py, qx, qy, ax, ay, bx, by))
                return 0.0;
            return Math.Min(Math.Min(PointSegment(px, py, ax, ay, bx, by), PointSegment(qx, qy, ax, ay, bx, by)),
                Math.Min(PointSegment(ax, ay, px, py, qx, qy), PointSegment(bx, by, px, py, qx, qy)));
        }

        static bool Crosses(double px, double py, double qx, double qy, double ax, double ay, double bx, double by)
        {
            double d1 = Cross(bx - ax, by - ay, px - ax, py - ay), d2 = Cross(bx - ax, by - ay, qx - ax, qy - ay);
            double d3 = Cross(qx - px, qy - py, ax - px, ay - py), d4 = Cross(qx - px, qy - py, bx - px, by - py);
            return d1 * d2 < 0.0 && d3 * d4 < 0.0;
        }

        static double Cross(double ux, double uy, double vx, double vy) => ux * vy - uy * vx;

        static double PointSegment(double x, double y, double ax, double ay, double bx, double by)
        {
            double ex = bx - ax, ey = by - ay, ee = ex * ex + ey * ey;
            double u = ee > 0.0 ? Math.Clamp(((x - ax) * ex + (y - ay) * ey) / ee, 0.0, 1.0) : 0.0;
            double dx = ax + u * ex - x, dy = ay + u * ey - y;
            return Math.Sqrt(dx * dx + dy * dy);
        }

        static float Uniform(Random random, float min, float max) => min + (float)random.NextDouble() * (max - min);
    }
}
