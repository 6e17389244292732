using System;
using System.Numerics;

namespace Touchdown.Tests
{
    /// <summary>
    /// Seeded fixed-step runs for the <see cref="PathBend"/> tests: the float samples the integrator really produces, with
    /// the bend the search would use for them (<see cref="FixedStepIntegrator.PlainBend"/> for plain steps,
    /// <see cref="BlockSearch.MeasuredBend"/> otherwise), and the truth those are checked against, computed here in double
    /// from the samples (differences of floats are exact in double).
    /// </summary>
    internal static class BendRuns
    {
        /// <summary>One run: its samples, the bend under test and what the run exercised.</summary>
        internal sealed class Run
        {
            public Vector2[] Samples;
            public PathBend Bend;
            public string Case;

            /// <summary>Plain steps: h²·a for the longer of the rise and fall accelerations, in double (zero without gravity).</summary>
            public double LongerX, LongerY;

            /// <summary>Some steps rose and some fell (the second differences take both accelerations).</summary>
            public bool Turns;

            /// <summary>The speed cap scaled at least one step.</summary>
            public bool Capped;
        }

        /// <summary>A time-varying extra acceleration: a Lissajous gust of amplitude A, turning with the time.</summary>
        internal struct Gust : IAccelerationHook
        {
            public double Amplitude, Frequency, PhaseX, PhaseY;

            public Vector2 GetAcceleration(float time, Vector2 position, Vector2 velocity) => new Vector2(
                (float)(Amplitude * Math.Cos(Frequency * time + PhaseX)), (float)(Amplitude * Math.Sin(1.3 * Frequency * time + PhaseY)));
        }

        static double LogUniform(Random random, double lo, double hi) => Math.Exp(Math.Log(lo) + (Math.Log(hi) - Math.Log(lo)) * random.NextDouble());

        static Vector2 Polar(double length, double angle) => new Vector2((float)(length * Math.Cos(angle)), (float)(length * Math.Sin(angle)));

        static float Multiplier(Random random, double lo, double hi)
        {
            double pick = random.NextDouble();
            return pick < 0.1 ? 0f : pick < 0.2 ? 1f : (float)(lo + (hi - lo) * random.NextDouble());
        }

        /// <summary>
        /// Plain steps (no damping, terminal speed, cap or hook). <paramref name="moderate"/>: coordinates and speeds up to 10,
        /// h from 0.015 s, gravity 5..30 and a multiplier of at least 1 (where the bound must be tight); otherwise h from
        /// 10⁻⁴ s to 0.05 s, gravity 10⁻⁶..10⁴ in any direction (or none), multipliers 0..100, coordinates up to 10⁶.
        /// A third of the runs start rising towards an apex inside the run.
        /// </summary>
        internal static Run Plain(Random random, bool moderate)
        {
            double scale = moderate ? 10 : LogUniform(random, 0.1, 1e6);
            var position = new Vector2((float)((random.NextDouble() * 2 - 1) * scale), (float)((random.NextDouble() * 2 - 1) * scale));
            double gravity = moderate ? 5 + 25 * random.NextDouble() : random.NextDouble() < 0.05 ? 0 : LogUniform(random, 1e-6, 1e4);
            double angle = random.NextDouble() * 2 * Math.PI;
            Vector2 g = Polar(gravity, angle);
            var settings = PredictionSettings.Default;
            settings.FixedDeltaTime = (float)(moderate ? 0.015 + 0.035 * random.NextDouble() : LogUniform(random, 1e-4, 0.05));
            settings.RiseGravityMultiplier = moderate ? (float)(4 * random.NextDouble()) : Multiplier(random, 0, 100);
            settings.FallGravityMultiplier = moderate ? (float)(1 + 3 * random.NextDouble()) : Multiplier(random, 0, 100);
            settings.MaxTranslationSpeed = 1e30f;
            int steps = 2 + random.Next(63);
            double h = settings.FixedDeltaTime;

            Vector2 velocity;
            double pick = random.NextDouble();
            if (pick < 0.33)
            {
                // Against gravity, so that the rise ends after m steps, plus some speed across it.
                double up = gravity * settings.RiseGravityMultiplier * h * (1 + random.Next(steps));
                velocity = Polar(up, angle + Math.PI) + Polar(random.NextDouble() * (moderate ? 5 : up), angle + Math.PI / 2);
            }
            else
                velocity = pick < 0.38 ? Vector2.Zero : Polar(moderate ? 10 * random.NextDouble() : LogUniform(random, 1e-3, 1e3), random.NextDouble() * 2 * Math.PI);
            if (moderate && velocity.Length() > 10f)
                velocity *= 10f / velocity.Length();

            var launch = new LaunchState(position, velocity, g);
            var body = new FixedStepIntegrator(launch, settings);
            var hook = new NoExtraAcceleration();
            var run = new Run { Samples = new Vector2[steps + 1] };
            run.Samples[0] = body.Position;
            Vector2 startVelocity = body.Velocity;
            bool rose = false, fell = false;
            for (int k = 1; k <= steps; k++)
            {
                bool rising = (double)body.Velocity.X * g.X + (double)body.Velocity.Y * g.Y < 0;
                rose |= rising;
                fell |= !rising;
                body.Step(ref hook);
                run.Samples[k] = body.Position;
            }
            if (!body.HasPlainRecurrence || body.Clamped)
                throw new InvalidOperationException("a plain run must have plain steps");
            double longer = Math.Max(settings.RiseGravityMultiplier, settings.FallGravityMultiplier);
            run.LongerX = h * h * g.X * longer;
            run.LongerY = h * h * g.Y * longer;
            run.Turns = rose && fell && gravity > 0;
            run.Bend = body.PlainBend(run.Samples[0], startVelocity, body.Velocity, steps);
            run.Case = $"plain{(moderate ? " moderate" : "")}: steps {steps}, h {h:R}, start {position}, velocity {velocity}, gravity {g}, "
                + $"rise ×{settings.RiseGravityMultiplier:R}, fall ×{settings.FallGravityMultiplier:R}";
            return run;
        }

        /// <summary>
        /// Steps the recurrence alone does not describe, measured from the samples: damping (0..5 /s), a terminal speed, a
        /// speed cap that acts, a time-varying hook, each in some of the runs (a fifth of the runs have none: plain samples
        /// measured), gravity 10⁻³..10³ or none, coordinates up to 10⁶.
        /// </summary>
        internal static Run Measured(Random random)
        {
            double scale = LogUniform(random, 0.1, 1e6);
            var position = new Vector2((float)((random.NextDouble() * 2 - 1) * scale), (float)((random.NextDouble() * 2 - 1) * scale));
            double gravity = random.NextDouble() < 0.05 ? 0 : LogUniform(random, 1e-3, 1e3);
            Vector2 g = Polar(gravity, random.NextDouble() * 2 * Math.PI);
            var settings = PredictionSettings.Default;
            settings.FixedDeltaTime = (float)LogUniform(random, 1e-4, 0.05);
            settings.RiseGravityMultiplier = Multiplier(random, 0, 10);
            settings.FallGravityMultiplier = Multiplier(random, 0, 10);
            int steps = 2 + random.Next(63);
            double h = settings.FixedDeltaTime, duration = h * steps;
            Vector2 velocity = Polar(LogUniform(random, 1e-3, 1e3), random.NextDouble() * 2 * Math.PI);
            double speed = velocity.Length() + gravity * duration;

            bool none = random.NextDouble() < 0.2;
            float damping = !none && random.NextDouble() < 0.4 ? (float)(5 * random.NextDouble()) : 0f;
            if (!none && random.NextDouble() < 0.3)
                settings.TerminalSpeed = (float)((0.1 + random.NextDouble()) * speed);
            bool gusty = !none && random.NextDouble() < 0.5;
            var hook = new Gust
            {
                Amplitude = gusty ? (0.1 + 3 * random.NextDouble()) * Math.Max(gravity, 1) : 0,
                Frequency = LogUniform(random, 0.5, 50) / Math.Max(duration, 1e-3),
                PhaseX = random.NextDouble() * 6.3,
                PhaseY = random.NextDouble() * 6.3,
            };
            speed += hook.Amplitude * duration;
            bool capped = !none && random.NextDouble() < 0.3;
            settings.MaxTranslationSpeed = capped ? (float)((0.5 + 0.45 * random.NextDouble()) * speed) : 1e30f;

            var body = new FixedStepIntegrator(new LaunchState(position, velocity, g, 1f, damping), settings);
            var run = new Run { Samples = new Vector2[steps + 1] };
            run.Samples[0] = body.Position;
            for (int k = 1; k <= steps; k++)
            {
                body.Step(ref hook);
                run.Samples[k] = body.Position;
            }
            run.Capped = body.Clamped;
            run.Bend = BlockSearch.MeasuredBend(run.Samples);
            run.Case = $"measured: steps {steps}, h {h:R}, start {position}, velocity {velocity}, gravity {g}, damping {damping:R}, "
                + $"terminal {settings.TerminalSpeed:R}, cap {settings.MaxTranslationSpeed:R}, gust {hook.Amplitude:R} at {hook.Frequency:R}";
            return run;
        }

        /// <summary>x_{k+1} − 2·x_k + x_{k−1} of float samples, in double (exact).</summary>
        internal static (double X, double Y) SecondDifference(Vector2[] samples, int k) => (
            ((double)samples[k + 1].X - samples[k].X) - ((double)samples[k].X - samples[k - 1].X),
            ((double)samples[k + 1].Y - samples[k].Y) - ((double)samples[k].Y - samples[k - 1].Y));

        /// <summary>Distance of (x, y) from the segment 0 → <paramref name="axis"/>, in double.</summary>
        internal static double DistanceFromAxis(double x, double y, Vector2 axis)
        {
            double cx = axis.X, cy = axis.Y, squared = cx * cx + cy * cy;
            double t = squared > 0 ? Math.Max(0, Math.Min(1, (x * cx + y * cy) / squared)) : 0;
            double rx = x - t * cx, ry = y - t * cy;
            return Math.Sqrt(rx * rx + ry * ry);
        }

        /// <summary>
        /// Why the bend does not describe the samples (a second difference longer than the size, or farther than the spread
        /// from the segment 0 → axis), or null.
        /// </summary>
        internal static string Violation(Vector2[] samples, in PathBend bend)
        {
            for (int k = 1; k + 1 < samples.Length; k++)
            {
                (double x, double y) = SecondDifference(samples, k);
                double length = Math.Sqrt(x * x + y * y);
                if (!(length <= bend.Size))
                    return $"Δ²x_{k} = ({x:R}, {y:R}) longer than the size {bend.Size:R}";
                double off = DistanceFromAxis(x, y, bend.Axis);
                if (!(off <= bend.Spread))
                    return $"Δ²x_{k} = ({x:R}, {y:R}) lies {off:R} from 0 → {bend.Axis}, beyond the spread {bend.Spread:R}";
            }
            return null;
        }
    }
}
