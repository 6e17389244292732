using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// The block search's conservative casts must cover the whole path they stand for: for every conservative query of
    /// seeded predictions (normal scenes, large coordinates, tiny steps, near-zero gravity, float-exact parabolas), the
    /// largest distance of the covered path from the query's chord, computed here in double from the samples (fixed-step)
    /// or the closed-form curve (analytic), must not exceed the query's inflation less the skin the exact casts add.
    /// </summary>
    public class InflationMarginTests
    {
        const int k_Seed = 20261218;
        const int k_Scenes = 600;
        const string k_Large = "large coordinates";
        const string k_Exact = "float-exact parabola";

        /// <summary>Passes every query to a test world and keeps the conservative ones.</summary>
        sealed class RecordingCaster : ISegmentCaster
        {
            readonly SegmentTestWorld m_World;
            public readonly List<SweepQuery> Conservative = new List<SweepQuery>();

            public RecordingCaster(SegmentTestWorld world) => m_World = world;

            public bool SupportsProbe => true;

            public bool Cast(in SweepQuery query, out CastHit hit)
            {
                if (query.Conservative)
                    Conservative.Add(query);
                return m_World.Cast(query, out hit);
            }
        }

        /// <summary>One seeded launch with its settings and a few surfaces near its path.</summary>
        struct Scene
        {
            public LaunchState Launch;
            public PredictionSettings Settings;
            public SegmentTestWorld World;
            public string Kind;
        }

        static Scene MakeScene(Random random, int index, MotionModel model)
        {
            int kind = index % 6;
            double offset = kind == 1 ? Math.Pow(10, 4 + 2 * random.NextDouble()) * (random.NextDouble() < 0.5 ? -1 : 1) : 0;
            double offsetY = kind == 1 ? Math.Pow(10, 4 + 2 * random.NextDouble()) * (random.NextDouble() < 0.5 ? -1 : 1) : 0;
            float step = kind == 2 ? (float)(1e-4 + random.NextDouble() * 1e-3) : (float)(0.005 + random.NextDouble() * 0.045);
            double gravity = kind == 3 ? Math.Pow(10, -7 + 4 * random.NextDouble()) : 2 + random.NextDouble() * 20;
            double angle = -Math.PI / 2 + (random.NextDouble() - 0.5) * 0.6;
            var g = new Vector2((float)(gravity * Math.Cos(angle)), (float)(gravity * Math.Sin(angle)));
            var position = new Vector2((float)(offset + random.NextDouble() * 20 - 10), (float)(offsetY + random.NextDouble() * 20 - 10));
            double speed = kind == 3 && random.NextDouble() < 0.5 ? random.NextDouble() * 1e-2 : random.NextDouble() * 30;
            double heading = random.NextDouble() * 2 * Math.PI;
            var velocity = new Vector2((float)(speed * Math.Cos(heading)), (float)(speed * Math.Sin(heading)));
            if (kind == 4)
            {
                // Float-exact parabola: power-of-two step and gravity, small integer start, quarter-unit velocity: the
                // samples carry no rounding, every second difference is the same, the bound is attained at the middle.
                step = 1f / 64;
                g = new Vector2(0f, -8f);
                position = new Vector2(random.Next(-8, 8), random.Next(-8, 8));
                velocity = new Vector2(random.Next(-40, 40) / 4f, random.Next(-40, 40) / 4f);
            }

            if (kind == 5)
            {
                // A bound far below half an ulp of a large skin: skin + bound rounds back to the skin.
                step = (float)(1e-3 + random.NextDouble() * 9e-3);
                double weak = Math.Pow(10, -5 + 3 * random.NextDouble());
                g = new Vector2((float)(weak * Math.Cos(angle)), (float)(weak * Math.Sin(angle)));
                velocity *= 0.03f;
            }

            var settings = PredictionSettings.Default;
            settings.Model = model;
            settings.FixedDeltaTime = step;
            settings.TimeStep = step;
            settings.MaxSteps = 200 + random.Next(200);
            settings.MaxTime = 600f;
            double skin = random.NextDouble();
            settings.ContactOffset = kind == 5 ? (float)(0.25 + random.NextDouble() * 0.75)
                : skin < 0.3 ? 0f : skin < 0.6 ? 0.01f : (float)(random.NextDouble() * 0.2);
            settings.MaxTranslationSpeed = 1e6f;
            float damping = model == MotionModel.FixedStep && random.NextDouble() < 0.3 ? (float)(random.NextDouble() * 2) : 0f;

            // Surfaces scattered over the region the flight covers: conservative spans hit them and split.
            double reach = Math.Max(1.0, speed * step * settings.MaxSteps * 0.5);
            var world = new SegmentTestWorld();
            for (int i = 0; i < 6; i++)
            {
                var a = new Vector2((float)(position.X + (random.NextDouble() * 2 - 1) * reach), (float)(position.Y + (random.NextDouble() * 2 - 1) * reach));
                var b = new Vector2((float)(a.X + (random.NextDouble() * 2 - 1) * reach * 0.3), (float)(a.Y + (random.NextDouble() * 2 - 1) * reach * 0.3));
                world.Add(a, b);
            }
            return new Scene
            {
                Launch = new LaunchState(position, velocity, g, 1f, damping),
                Settings = settings,
                World = world,
                Kind = new[] { "normal", k_Large, "tiny step", "near-zero gravity", k_Exact, "large skin, weak gravity" }[kind],
            };
        }

        /// <summary>Distance from p to the segment a–b, in double.</summary>
        static double Distance(double px, double py, Vector2 a, Vector2 b)
        {
            double dx = (double)b.X - a.X, dy = (double)b.Y - a.Y;
            double ex = px - a.X, ey = py - a.Y;
            double lengthSquared = dx * dx + dy * dy;
            double t = lengthSquared > 0 ? Math.Max(0, Math.Min(1, (ex * dx + ey * dy) / lengthSquared)) : 0;
            double rx = ex - t * dx, ry = ey - t * dy;
            return Math.Sqrt(rx * rx + ry * ry);
        }

        [Test]
        public void FixedStep_ConservativeInflationCoversThePolyline()
        {
            var random = new Random(k_Seed);
            var failures = new List<string>();
            int queries = 0, shifted = 0;
            double tightest = double.PositiveInfinity;
            for (int scene = 0; scene < k_Scenes; scene++)
            {
                Scene s = MakeScene(random, scene, MotionModel.FixedStep);
                int steps = s.Settings.EffectiveSteps;
                var samples = new Vector2[steps + 1];
                var integrator = new FixedStepIntegrator(s.Launch, s.Settings);
                var hook = new NoExtraAcceleration();
                samples[0] = integrator.Position;
                for (int k = 1; k <= steps; k++)
                {
                    integrator.Step(ref hook);
                    samples[k] = integrator.Position;
                }

                var caster = new RecordingCaster(s.World);
                LandingSolver.Predict(s.Launch, s.Settings, ref caster);
                double step = s.Settings.FixedDeltaTime;
                foreach (SweepQuery q in caster.Conservative)
                {
                    queries++;
                    int lo = (int)Math.Round(q.StartTime / step), hi = (int)Math.Round(q.EndTime / step);
                    // The chord is the span's samples, or both shifted by one vector towards where the path bulges
                    // (PathBend.SpanSweep): the same at both ends up to the rounding of the shifted ends.
                    Vector2 shift = q.Start - samples[lo], shiftAtEnd = q.End - samples[hi];
                    double endScale = Math.Abs(samples[hi].X) + Math.Abs(samples[hi].Y) + Math.Abs(shift.X) + Math.Abs(shift.Y);
                    Assert.That((shiftAtEnd - shift).Length(), Is.LessThanOrEqualTo(4e-7 * endScale), $"seed {k_Seed} scene {scene}: one shift for samples {lo}, {hi}");
                    if (shift != Vector2.Zero)
                        shifted++;
                    double deviation = 0;
                    for (int k = lo; k <= hi; k++)
                        deviation = Math.Max(deviation, Distance(samples[k].X, samples[k].Y, q.Start, q.End));
                    double covered = (double)q.Inflation - s.Settings.ContactOffset;
                    if (s.Kind == k_Exact && deviation > 0)
                        tightest = Math.Min(tightest, (covered - deviation) / deviation);
                    if (covered < deviation)
                        failures.Add($"scene {scene} ({s.Kind}) samples {lo}..{hi}: inflation − skin {covered:R} < deviation {deviation:R}");
                }
            }
            Assert.That(queries, Is.GreaterThan(k_Scenes));
            Assert.That(failures, Is.Empty, $"seed {k_Seed}: {failures.Count} of {queries} conservative queries too thin; first: {(failures.Count > 0 ? failures[0] : "")}");
            // The float-exact parabolas reach the bound: their inflation exceeds the farthest vertex only by the rounding slack
            // of the bend (plain steps take it from the recurrence, FixedStepIntegrator.PlainBend, whose allowance for the
            // rounding of positions of a few units is under 3·10⁻³ of h²·|g| there), so any inflation thinner than the bound
            // fails above.
            Assert.That(tightest, Is.LessThan(3e-3), $"seed {k_Seed}: closest relative slack of a float-exact parabola (an inflation wider than the bound needs no longer meets it)");
            Assert.That(shifted, Is.GreaterThan(queries / 2), $"seed {k_Seed}: most sweeps are one-sided (a shifted chord), so those are what is checked");
        }

        [Test]
        public void Analytic_ConservativeInflationCoversTheCurve()
        {
            var random = new Random(k_Seed + 1);
            var failures = new List<string>();
            int queries = 0;
            double fullest = 0;
            for (int scene = 0; scene < k_Scenes; scene++)
            {
                Scene s = MakeScene(random, scene, MotionModel.Analytic);
                var curve = new AnalyticTrajectory(s.Launch, s.Settings);
                var caster = new RecordingCaster(s.World);
                LandingSolver.Predict(s.Launch, s.Settings, ref caster);
                Vector2 p = s.Launch.Position, v = s.Launch.Velocity, g = s.Launch.Gravity * s.Launch.GravityScale;
                double step = s.Settings.TimeStep;
                foreach (SweepQuery q in caster.Conservative)
                {
                    queries++;
                    int pieces = 16 * Math.Max(1, (int)Math.Round((q.EndTime - q.StartTime) / step));
                    double deviation = 0;
                    for (int i = 0; i <= pieces; i++)
                    {
                        double t = q.StartTime + ((double)q.EndTime - q.StartTime) * i / pieces;
                        // The closed form in double, and the float curve the exact casts sweep between its points.
                        double x = p.X + v.X * t + 0.5 * g.X * t * t, y = p.Y + v.Y * t + 0.5 * g.Y * t * t;
                        deviation = Math.Max(deviation, Distance(x, y, q.Start, q.End));
                        Vector2 f = curve.PositionAt((float)t);
                        deviation = Math.Max(deviation, Distance(f.X, f.Y, q.Start, q.End));
                    }
                    if (s.Kind == k_Large)
                        fullest = Math.Max(fullest, deviation / q.Inflation);
                    if (q.Inflation < deviation)
                        failures.Add($"scene {scene} ({s.Kind}) t {q.StartTime:R}..{q.EndTime:R}: inflation {q.Inflation:R} < deviation {deviation:R}");
                }
            }
            Assert.That(queries, Is.GreaterThan(k_Scenes));
            Assert.That(failures, Is.Empty, $"seed {k_Seed + 1}: {failures.Count} of {queries} conservative queries too thin; first: {(failures.Count > 0 ? failures[0] : "")}");
            // Far from the origin the rounding allowance is what covers the samples, and they use a good part of it.
            Assert.That(fullest, Is.GreaterThan(0.5), $"seed {k_Seed + 1}: largest share of the inflation a far-off curve uses");
        }
    }
}
