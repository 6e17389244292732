using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// <see cref="CastHit.SurfaceVelocity"/>: the moving-terrain caster reports the velocity of the mover's material point
    /// at the contact (x(t) = pivot + u·t + R(ω·t)·(x − pivot), so u + ω × (p − pivot − u·t)), zero for static surfaces; and
    /// the fixed-step model measures the approach against it where the engine stops the body at its time of impact.
    /// </summary>
    public class SurfaceVelocityTests
    {
        const int k_Seed = 20261221;
        const int k_Casts = 3000;
        const float k_G = 9.81f;

        static Vector2 Polar(double length, double degrees) =>
            new Vector2((float)(length * Math.Cos(degrees * Math.PI / 180)), (float)(length * Math.Sin(degrees * Math.PI / 180)));

        /// <summary>Signed distance of p from the boundary of the box (centre, half size, angle in degrees), in double.</summary>
        static double BoxBoundaryDistance(double px, double py, Vector2 center, Vector2 half, double degrees)
        {
            double a = -degrees * Math.PI / 180, x = px - center.X, y = py - center.Y;
            double lx = Math.Abs(Math.Cos(a) * x - Math.Sin(a) * y) - half.X, ly = Math.Abs(Math.Sin(a) * x + Math.Cos(a) * y) - half.Y;
            if (lx <= 0 && ly <= 0)
                return Math.Max(lx, ly);
            return Math.Sqrt(Math.Pow(Math.Max(lx, 0), 2) + Math.Pow(Math.Max(ly, 0), 2));
        }

        [Test]
        public void MovingTerrainCaster_Hits_CarryTheMoverVelocityAtTheContactPoint()
        {
            var random = new Random(k_Seed);
            int exact = 0, conservative = 0, turning = 0;
            for (int i = 0; i < k_Casts; i++)
            {
                var center = new Vector2((float)(random.NextDouble() * 6 - 3), (float)(random.NextDouble() * 6 - 3));
                var half = new Vector2(3f, 0.5f);
                double tilt = random.NextDouble() * 360;
                var world = new ReferenceWorld();
                world.AddBox(center, 2f * half, (float)tilt);
                Vector2 u = Polar(5 * random.NextDouble(), random.NextDouble() * 360);
                float omega = random.NextDouble() < 0.3 ? 0f : (float)(random.NextDouble() * 120 - 60);
                var pivot = new Vector2((float)(random.NextDouble() * 6 - 3), (float)(random.NextDouble() * 6 - 3));
                var mover = new TerrainMover(world, u, omega, pivot, 40);
                var probe = ProbeShape.Circle(0.2f);
                var caster = new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(new ReferenceWorld(), probe), probe, new[] { mover });

                // A sweep from 3 units off the box, towards where its centre is at the end time.
                float t0 = (float)(2 * random.NextDouble()), t1 = t0 + (float)(0.01 + 0.3 * random.NextDouble());
                Vector2 start = mover.PositionOf(center, t0) + Polar(3, random.NextDouble() * 360);
                Vector2 end = mover.PositionOf(center, t1) + Polar(random.NextDouble(), random.NextDouble() * 360);
                bool isConservative = random.NextDouble() < 0.3;
                var query = new SweepQuery(start, end, (float)(0.05 * random.NextDouble()), isConservative, t0, t1);
                if (!caster.Cast(query, out CastHit hit))
                    continue;
                string context = $"seed {k_Seed} cast {i}: u {u}, ω {omega:R}°/s, pivot {pivot}, box {center} at {tilt:R}°, t {t0:R}..{t1:R}, conservative {isConservative}";
                Assert.That(hit.SurfaceId, Is.EqualTo(41), context);

                // The contact time, the mover's pivot then, and the rigid motion's velocity field at the reported point.
                double time = isConservative ? t0 : t0 + (double)hit.Fraction * (t1 - t0);
                double w = omega * Math.PI / 180;
                double cx = pivot.X + u.X * time, cy = pivot.Y + u.Y * time;
                double rx = hit.Point.X - cx, ry = hit.Point.Y - cy;
                double vx = u.X - w * ry, vy = u.Y + w * rx;
                double error = Math.Sqrt(Math.Pow(hit.SurfaceVelocity.X - vx, 2) + Math.Pow(hit.SurfaceVelocity.Y - vy, 2));
                Assert.That(error, Is.LessThanOrEqualTo(1e-5 * (1 + Math.Sqrt(vx * vx + vy * vy))), $"{context}: velocity {hit.SurfaceVelocity} against ({vx:R}, {vy:R})");

                if (isConservative)
                {
                    conservative++;
                    continue;
                }
                // The point is the mover's: taken back to its pose at time 0 it lies on the box's boundary, to the frozen
                // angle's error (|ω|·R·Δt/(2·pieces), at most 10⁻³ unless the 16 pieces cap it; R from the pivot to the
                // farthest corner) and the cast's rounding; so the velocity is that of the touched material point.
                double back = -w * time, bx = Math.Cos(back) * rx - Math.Sin(back) * ry + pivot.X, by = Math.Sin(back) * rx + Math.Cos(back) * ry + pivot.Y;
                double reach = Math.Sqrt(Math.Pow(Math.Abs(center.X - pivot.X) + half.Length(), 2) + Math.Pow(Math.Abs(center.Y - pivot.Y) + half.Length(), 2));
                double frozen = Math.Max(MovingTerrainCaster<ReferenceCaster>.RotationTolerance,
                    Math.Abs(w) * reach * (t1 - t0) / (2 * MovingTerrainCaster<ReferenceCaster>.MaxRotationPieces));
                Assert.That(Math.Abs(BoxBoundaryDistance(bx, by, center, half, tilt)), Is.LessThanOrEqualTo(frozen + 1e-4), $"{context}: the point on the mover");
                exact++;
                if (omega != 0f)
                    turning++;
            }
            Assert.That(exact, Is.GreaterThan(k_Casts / 3), $"seed {k_Seed}: exact hits");
            Assert.That(turning, Is.GreaterThan(k_Casts / 5), $"seed {k_Seed}: exact hits on turning movers");
            Assert.That(conservative, Is.GreaterThan(k_Casts / 10), $"seed {k_Seed}: conservative hits");
        }

        [TestCase(0f, 3f, 2f, 0f, 1.2f)]
        [TestCase(20f, -4f, 1.5f, 0f, 1.0f)]
        [TestCase(-25f, 5f, 3f, 1.5f, 0.6f)]
        [TestCase(30f, -6f, 0.5f, -2f, 0.9f)]
        public void FixedStepDrop_OntoAPlatformMovingUpAndSideways_StopsWhereTheGapRecurrenceSays(
            float tiltDegrees, float ux, float uy, float vx, float height)
        {
            // A 40 × 1 slab tilted by θ, translating with u; its top face has the normal n = (−sin θ, cos θ). The body
            // (circle r) starts `height` above the face with velocity (vx, 0); fixed-step positions in double are
            // x_k = x0 + k·h·v0 + g·h²·k(k+1)/2. The gap n·(x_k − u·k·h − c) − 1/2 − r closes linearly within each step in the
            // platform's frame, so Box2D's rule applies to it as to static ground (Reference.Box2DRegisters). The approach
            // in that frame is the body's step less h·u: n·u adds to the closing speed, and the sideways part of u turns
            // the approach direction away from the body's.
            const float r = 0.25f, h = 0.02f, skin = 0.01f;
            double theta = tiltDegrees * Math.PI / 180;
            double nx = -Math.Sin(theta), ny = Math.Cos(theta);
            var center = new Vector2(0f, -0.5f);
            var u = new Vector2(ux, uy);
            float y0 = center.Y + (float)((0.5 + r + height) / ny);
            var x0 = new Vector2(0f, y0);
            var v0 = new Vector2(vx, 0f);
            var world = new ReferenceWorld();
            world.AddBox(center, new Vector2(40f, 1f), tiltDegrees);
            var probe = ProbeShape.Circle(r);
            var caster = new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(new ReferenceWorld(), probe), probe, new[] { new TerrainMover(world, u) });
            LandingResult result = LandingSolver.Predict(new LaunchState(x0, v0, new Vector2(0f, -k_G)), PredictionSettings.Default, ref caster);

            (double X, double Y) Body(int k) => (x0.X + k * h * (double)v0.X, x0.Y - k_G * (double)h * h * k * (k + 1) / 2.0);
            double Gap(int k)
            {
                (double bx, double by) = Body(k);
                return nx * (bx - ux * k * (double)h - center.X) + ny * (by - uy * k * (double)h - center.Y) - 0.5 - r;
            }
            int n = 0, step = 0;
            double fraction = 0.0, gap = 0.0;
            while (step == 0 && n < 1000)
            {
                n++;
                Reference.Box2DRegisters(n, Gap(n - 1), Gap(n), skin, out step, out fraction, out gap);
            }
            Assert.That(step, Is.EqualTo(n), "the case is a time-of-impact stop (registered in the step that reaches the gap)");
            double time = (n - 1 + fraction) * h;
            (double ax, double ay) = Body(n - 1);
            (double bx, double by) = Body(n);
            double comX = ax + fraction * (bx - ax), comY = ay + fraction * (by - ay);

            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Step, Is.EqualTo(step));
            Assert.That(result.Time, Is.EqualTo(time).Within(1e-5), "when the gap in the platform's frame is T");
            Assert.That(result.CenterOfMass.X, Is.EqualTo(comX).Within(1e-4));
            Assert.That(result.CenterOfMass.Y, Is.EqualTo(comY).Within(1e-4));
            Assert.That(nx * (result.CenterOfMass.X - ux * time - center.X) + ny * (result.CenterOfMass.Y - uy * time - center.Y) - 0.5 - r,
                Is.EqualTo(gap).Within(1e-4), "the gap T above the platform where it is then");
            // The contact point slides back from the TOI cast's hit along the face and moves back with the face over that
            // back-off: on the face where it is at the stop (without the face's motion it would be off by up to slop/4).
            Assert.That(nx * (result.Point.X - ux * time - center.X) + ny * (result.Point.Y - uy * time - center.Y) - 0.5,
                Is.EqualTo(0.0).Within(1e-4), "the contact point on the face where it is at the stop");
            Assert.That(result.Normal.X, Is.EqualTo(nx).Within(1e-5));
            Assert.That(result.Normal.Y, Is.EqualTo(ny).Within(1e-5));
        }

        [Test]
        public void StaticSurfaces_AndAStillMover_GiveZeroVelocity()
        {
            var probe = ProbeShape.Circle(0.25f);
            var ground = new ReferenceWorld();
            ground.AddBox(new Vector2(0f, -0.5f), new Vector2(20f, 1f), 0f);
            var away = new ReferenceWorld();
            away.AddBox(new Vector2(50f, 50f), new Vector2(2f, 1f), 0f);
            var still = new ReferenceWorld();
            still.AddBox(new Vector2(-30f, -0.5f), new Vector2(4f, 1f), 0f);
            var movers = new[] { new TerrainMover(away, new Vector2(3f, 1f), 20f, default, 10), new TerrainMover(still, Vector2.Zero, 0f, default, 20) };
            var caster = new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(ground, probe), probe, movers);

            Assert.That(caster.Cast(new SweepQuery(new Vector2(0f, 2f), new Vector2(0f, -1f), 0f, false, 1f, 1.2f), out CastHit hit), Is.True);
            Assert.That(hit.SurfaceId, Is.EqualTo(1), "the static ground");
            Assert.That(hit.SurfaceVelocity, Is.EqualTo(Vector2.Zero));
            Assert.That(caster.Cast(new SweepQuery(new Vector2(-30f, 2f), new Vector2(-30f, -1f), 0f, false, 1f, 1.2f), out hit), Is.True);
            Assert.That(hit.SurfaceId, Is.EqualTo(21), "the still mover");
            Assert.That(hit.SurfaceVelocity, Is.EqualTo(Vector2.Zero));
            Assert.That(caster.Cast(new SweepQuery(new Vector2(0f, 2f), new Vector2(0f, -1f), 0.1f, true, 1f, 1.2f), out hit), Is.True);
            Assert.That(hit.SurfaceVelocity, Is.EqualTo(Vector2.Zero), "a conservative hit on the static ground");
            Assert.That(new CastHit(Vector2.Zero, Vector2.UnitY, Vector2.Zero, 0.5f, 1, false).SurfaceVelocity, Is.EqualTo(Vector2.Zero), "the static constructor");
        }
    }
}
