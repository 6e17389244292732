using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>Landings on moving terrain against closed forms and independent root finding.</summary>
    public class MovingTerrainTests
    {
        const float k_G = 9.81f;
        static readonly Vector2 k_Gravity = new Vector2(0f, -k_G);

        static MovingTerrainCaster<ReferenceCaster> Caster(ProbeShape probe, params TerrainMover[] movers) =>
            new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(new ReferenceWorld(), probe), probe, movers);

        static ReferenceWorld Slab(Vector2 center, Vector2 size, float angle = 0f)
        {
            var world = new ReferenceWorld();
            world.AddBox(center, size, angle);
            return world;
        }

        static PredictionSettings Analytic()
        {
            var s = PredictionSettings.Default;
            s.Model = MotionModel.Analytic;
            s.TimeStep = 0.02f;
            s.MaxTime = 20f;
            s.MaxSteps = 100_000;
            return s;
        }

        [TestCase(1.5f)]
        [TestCase(4f)]
        [TestCase(-0.5f)]
        public void DropOntoAPlatformMovingVertically_LandsWhenTheClosedFormSays(float rise)
        {
            // Body centre y_b = y0 − g·t²/2, platform top y_p = u·t: touching when y_b − r = y_p, so
            // t = (−u + √(u² + 2·g·(y0 − r))) / g, and the body is then at y = u·t + r.
            const float r = 0.25f, y0 = 5f;
            var caster = Caster(ProbeShape.Circle(r), new TerrainMover(Slab(new Vector2(0f, -0.5f), new Vector2(20f, 1f)), new Vector2(0f, rise)));
            LandingResult result = LandingSolver.Predict(new LaunchState(new Vector2(0f, y0), Vector2.Zero, k_Gravity), Analytic(), ref caster);

            double t = (-rise + Math.Sqrt(rise * rise + 2.0 * k_G * (y0 - r))) / k_G;
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Time, Is.EqualTo(t).Within(1e-4));
            Assert.That(result.CenterOfMass.Y, Is.EqualTo(rise * t + r).Within(1e-3));
            Assert.That(result.Point.Y, Is.EqualTo(rise * t).Within(1e-3));
            Assert.That(result.Normal.Y, Is.EqualTo(1f).Within(1e-5f));
        }

        [Test]
        public void FixedStepDrop_OntoARisingPlatform_HitsTheStepTheRelativeMotionSays()
        {
            // Fixed-step positions y_n = y0 − g·h²·n(n+1)/2 against the platform top u·n·h: the gap between the body's
            // bottom and the platform closes linearly within each step, so Box2D's registration rule applies to the gaps
            // as to flat static ground (Reference.Box2DRegisters: TOI phase of step n once the step ends below
            // T − slop/4, the body stopped at gap T; else the collide phase of step n + 1 once it ends within the skin).
            const float r = 0.25f, y0 = 4f, u = 2f, h = 0.02f, skin = 0.01f;
            var settings = PredictionSettings.Default;
            var caster = Caster(ProbeShape.Circle(r), new TerrainMover(Slab(new Vector2(0f, -0.5f), new Vector2(20f, 1f)), new Vector2(0f, u)));
            LandingResult result = LandingSolver.Predict(new LaunchState(new Vector2(0f, y0), Vector2.Zero, k_Gravity), settings, ref caster);

            double Gap(int k) => y0 - k_G * h * h * k * (k + 1) / 2.0 - r - u * k * h;
            int n = 0, step = 0;
            double fraction = 0.0, gap = 0.0;
            while (step == 0 && n < 1000)
            {
                n++;
                Reference.Box2DRegisters(n, Gap(n - 1), Gap(n), skin, out step, out fraction, out gap);
            }
            double time = (n - 1 + fraction) * h;
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Step, Is.EqualTo(step));
            Assert.That(result.Time, Is.EqualTo(time).Within(1e-5));
            Assert.That(result.CenterOfMass.Y, Is.EqualTo(u * time + r + gap).Within(1e-4), "the body, the gap the rule says above the platform then");
        }

        [Test]
        public void ApproachingWall_InZeroGravity_IsMetWhereTheGapCloses()
        {
            // Body drifting right at 0.1 m/s, wall face at x = 10 − 5·t: contact when 10 − 5·t − 0.1·t = r.
            const float r = 0.5f;
            var settings = PredictionSettings.Default;
            settings.ContactOffset = 0f;
            var caster = Caster(ProbeShape.Circle(r), new TerrainMover(Slab(new Vector2(11f, 0f), new Vector2(2f, 20f)), new Vector2(-5f, 0f)));
            LandingResult result = LandingSolver.Predict(new LaunchState(Vector2.Zero, new Vector2(0.1f, 0f), Vector2.Zero), settings, ref caster);
            double t = (10.0 - r) / 5.1;
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Time, Is.EqualTo(t).Within(1e-4));
            Assert.That(result.Point.X, Is.EqualTo(10.0 - 5.0 * t).Within(1e-3));
            Assert.That(result.Normal.X, Is.EqualTo(-1f).Within(1e-5f));
            Assert.That(result.CastCount, Is.LessThan(40), "conservative spans still clear the approach in few casts");
        }

        [Test]
        public void PlatformSlidingAway_IsMissed_AndStaticGroundBelowIsHit()
        {
            // The platform under the body moves away fast enough to be gone at the closed-form landing time.
            const float r = 0.25f;
            var ground = new ReferenceWorld();
            ground.AddBox(new Vector2(0f, -10.5f), new Vector2(100f, 1f), 0f);
            var platform = new TerrainMover(Slab(new Vector2(0f, -0.5f), new Vector2(2f, 1f)), new Vector2(10f, 0f), 0f, default, 100);
            var probe = ProbeShape.Circle(r);
            var caster = new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(ground, probe), probe, new[] { platform });
            LandingResult result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity), Analytic(), ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.SurfaceId, Is.EqualTo(1), "the static ground");
            Assert.That(result.Time, Is.EqualTo(Math.Sqrt(2.0 * (3.0 + 10.0 - r) / k_G)).Within(1e-4));

            var still = new TerrainMover(Slab(new Vector2(0f, -0.5f), new Vector2(2f, 1f)), Vector2.Zero, 0f, default, 100);
            caster = new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(ground, probe), probe, new[] { still });
            result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity), Analytic(), ref caster);
            Assert.That(result.SurfaceId, Is.EqualTo(101), "a still platform is hit, with its id offset");
        }

        [TestCase(30f, 1.5f)]
        [TestCase(-45f, 2.0f)]
        public void DropOntoARotatingPlank_MatchesBisectionOfTheDistance(float degreesPerSecond, float x)
        {
            // Plank 10 × 0.2 centred at the origin turning at ω: the circle centre (x, y0 − g·t²/2) touches it when its
            // distance to the plank's mid-line, |−sin θ·x + cos θ·y|, equals r + 0.1 (θ = ω·t, far from the plank's ends).
            const float r = 0.25f, y0 = 4f, half = 0.1f;
            var caster = Caster(ProbeShape.Circle(r), new TerrainMover(Slab(Vector2.Zero, new Vector2(10f, 2f * half)), Vector2.Zero, degreesPerSecond));
            LandingResult result = LandingSolver.Predict(new LaunchState(new Vector2(x, y0), Vector2.Zero, k_Gravity), Analytic(), ref caster);

            double w = degreesPerSecond * Math.PI / 180.0;
            double Gap(double t)
            {
                double th = w * t, y = y0 - 0.5 * k_G * t * t;
                return -Math.Sin(th) * x + Math.Cos(th) * y - (r + half);
            }
            double lo = 0.0, hi = 0.0;
            while (Gap(hi) > 0.0 && hi < 3.0)
            {
                lo = hi;
                hi += 1e-3; // the first sign change, scanned finely, then bisected
            }
            Assert.That(Gap(hi), Is.LessThan(0.0), "the scan found the touch");
            for (int i = 0; i < 60; i++)
            {
                double mid = 0.5 * (lo + hi);
                if (Gap(mid) > 0.0) lo = mid; else hi = mid;
            }
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Time, Is.EqualTo(lo).Within(1e-3), "the frozen-angle pieces keep the shape within 1 mm");
        }

        [Test]
        public void FixedStepDrop_OntoARotatingPlank_RegistersInTheStepTheGapsSay()
        {
            // Plank 10 × 0.2 centred at the origin turning at ω, a circle dropped from rest above it: the gap between the
            // circle and the plank's top face at sample n is −sin θ·x + cos θ·y_n − (r + 0.1) with θ = ω·n·h and the
            // fixed-step heights y_n = y0 − g·h²·n(n+1)/2 (far from the plank's ends). Box2D's rule on those gaps
            // (Reference.Box2DRegisters): the TOI phase of step n once the step ends below T − slop/4 from a start outside
            // the skin, else the collide phase of step n + 1 once it ends within the skin. The frozen-angle pieces of the
            // rotating mover move the plank by up to 1 mm, so scenes where a gap up to the registering step lies within
            // 3 mm of either threshold are skipped; the rest must register in the step the gaps say.
            const float r = 0.25f, y0 = 4f, half = 0.1f, h = 0.02f, skin = 0.01f;
            double target = Math.Max(Reference.LinearSlop, skin - 3 * Reference.LinearSlop), tolerance = Reference.LinearSlop / 4;
            const double margin = 3e-3;
            var settings = PredictionSettings.Default;
            int checkedScenes = 0;
            var failures = new System.Collections.Generic.List<string>();
            for (float degreesPerSecond = 15f; degreesPerSecond <= 95f; degreesPerSecond += 10f)
            {
                for (float x = 0.3f; x <= 2.45f; x += 0.15f)
                {
                    double w = degreesPerSecond * Math.PI / 180.0;
                    double Gap(int n)
                    {
                        double th = w * n * h, y = y0 - k_G * h * h * n * (n + 1) / 2.0;
                        return -Math.Sin(th) * x + Math.Cos(th) * y - (r + half);
                    }
                    int n = 0, step = 0;
                    bool clear = true;
                    while (step == 0 && n < 200)
                    {
                        n++;
                        double gap = Gap(n);
                        clear &= Math.Abs(gap - (target - tolerance)) > margin && Math.Abs(gap - skin) > margin;
                        Reference.Box2DRegisters(n, Gap(n - 1), gap, skin, out step, out _, out _);
                    }
                    if (step == 0 || !clear)
                        continue;
                    checkedScenes++;
                    var caster = Caster(ProbeShape.Circle(r), new TerrainMover(Slab(Vector2.Zero, new Vector2(10f, 2f * half)), Vector2.Zero, degreesPerSecond));
                    LandingResult result = LandingSolver.Predict(new LaunchState(new Vector2(x, y0), Vector2.Zero, k_Gravity), settings, ref caster);
                    if (result.Status != LandingStatus.Landed || result.Step != step)
                        failures.Add($"ω {degreesPerSecond}°/s, x {x}: {result.Status} in step {result.Step} at {result.Time}, the gaps say step {step}");
                }
            }
            Assert.That(checkedScenes, Is.GreaterThan(60), "most scenes are well-conditioned");
            Assert.That(failures, Is.Empty, $"{failures.Count} of {checkedScenes} scenes");
        }

        [Test]
        public void RotatingMover_WithABoxProbe_IsUnsupportedNotWrong()
        {
            var probe = ProbeShape.Box(new Vector2(0.5f, 0.5f));
            var caster = Caster(probe, new TerrainMover(Slab(Vector2.Zero, new Vector2(10f, 0.2f)), Vector2.Zero, 30f));
            LandingResult result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity), Analytic(), ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.UnsupportedProbe));
            var translating = Caster(probe, new TerrainMover(Slab(Vector2.Zero, new Vector2(10f, 0.2f)), new Vector2(1f, 0f)));
            Assert.That(LandingSolver.Predict(new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity), Analytic(), ref translating).Status,
                Is.EqualTo(LandingStatus.Landed));
        }

        [Test]
        public void BounceOnARisingPlatform_LeavesWithRestitutionOfTheRelativeSpeed()
        {
            // Analytic model: at the touch the relative normal speed is v − u; after it, u − e·(v − u).
            const float r = 0.25f, e = 0.5f, u = 1f;
            var caster = Caster(ProbeShape.Circle(r), new TerrainMover(Slab(new Vector2(0f, -0.5f), new Vector2(20f, 1f)), new Vector2(0f, u)));
            var motion = caster;
            var materials = SurfaceMaterialTable.Uniform(new SurfaceMaterial(0.4f, 0f));
            var bounce = BounceSettings.Default;
            bounce.MaxContacts = 2;
            bounce.BodyMaterial = new SurfaceMaterial(0.4f, e);
            var contacts = new BounceContact[2];
            BounceResult result = BounceSolver.Predict(new LaunchState(new Vector2(0f, 5f), Vector2.Zero, k_Gravity), Analytic(), bounce,
                ref caster, ref materials, ref motion, contacts);
            Assert.That(result.Count, Is.EqualTo(2));
            for (int k = 0; k < 2; k++)
            {
                float v = contacts[k].Contact.ImpactVelocity.Y;
                Assert.That(contacts[k].VelocityAfter.Y, Is.EqualTo(u - e * (v - u)).Within(1e-4f), $"contact {k + 1}");
                Assert.That(contacts[k].Contact.Point.Y, Is.EqualTo(u * contacts[k].Contact.Time).Within(1e-3f), "on the platform where it is then");
            }
        }
    }
}
