using System;
using System.Diagnostics;
using System.IO;
using System.Numerics;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// Cost of <see cref="JumpPlanner.Plan{TCaster}"/>: casts, model runs, wall-clock microseconds and heap bytes per plan, by
    /// constraint. Targets come from forward predictions of seeded random jumps (SplitMix, fixed seed) from a standing capsule on
    /// a level of steps, platforms and a slope, so each target is known to be reachable; the table also counts how many plans
    /// were found. The plans run twice: once to warm up (JIT, the world's index), once measured.
    /// </summary>
    public static class PlanReport
    {
        const int k_Targets = 400;
        const ulong k_Seed = 20261218;

        enum Kind { MinimumSpeed, Speed, HighArc, FlightTime, ApexHeight }

        struct Case
        {
            public LaunchState Launch;
            public Vector2 Target;
            public float Speed;
            public float Time;
            public float Apex;
        }

        /// <summary>Writes the table.</summary>
        /// <param name="writer">Destination.</param>
        public static void Write(TextWriter writer)
        {
            var world = Level();
            var caster = new ReferenceCaster(world, ProbeShape.Capsule(new Vector2(0.5f, 1.2f)));
            PredictionSettings settings = PredictionSettings.Default;
            Case[] cases = Cases(ref caster, settings);

            var table = new MarkdownTable("Constraint", "Found", "Casts / plan", "Model runs / plan", "µs / plan", "Bytes / plan");
            foreach (Kind kind in Enum.GetValues<Kind>())
            {
                Run(kind, cases, settings, ref caster, out _, out _, out _); // warm-up
                long bytes = GC.GetAllocatedBytesForCurrentThread();
                long start = Stopwatch.GetTimestamp();
                Run(kind, cases, settings, ref caster, out int found, out long casts, out long runs);
                long ticks = Stopwatch.GetTimestamp() - start;
                bytes = GC.GetAllocatedBytesForCurrentThread() - bytes;
                double n = cases.Length;
                double microseconds = ticks * 1e6 / Stopwatch.Frequency / n;
                table.Add(kind.ToString(), found + " / " + cases.Length, MarkdownTable.Num(casts / n), MarkdownTable.Num(runs / n),
                    MarkdownTable.Num(microseconds), MarkdownTable.Num(bytes / n));
            }
            writer.WriteLine("### Jump planning (fixed-step model, capsule 0.5 × 1.2, reference caster)");
            writer.WriteLine();
            table.Write(writer);
        }

        static void Run(Kind kind, Case[] cases, in PredictionSettings settings, ref ReferenceCaster caster, out int found, out long casts, out long runs)
        {
            found = 0;
            casts = 0;
            runs = 0;
            for (int i = 0; i < cases.Length; i++)
            {
                JumpConstraint constraint = kind switch
                {
                    Kind.Speed => JumpConstraint.Speed(cases[i].Speed),
                    Kind.HighArc => JumpConstraint.Speed(cases[i].Speed, true),
                    Kind.FlightTime => JumpConstraint.FlightTime(cases[i].Time),
                    Kind.ApexHeight => JumpConstraint.ApexHeight(cases[i].Apex),
                    _ => JumpConstraint.MinimumSpeed(),
                };
                JumpPlan plan = JumpPlanner.Plan(cases[i].Launch, cases[i].Target, constraint, settings, ref caster);
                found += plan.IsFound ? 1 : 0;
                casts += plan.Casts;
                runs += plan.Iterations;
            }
        }

        // Random jumps from standing positions; each one's first contact becomes a target, its speed, time and apex the constraints.
        static Case[] Cases(ref ReferenceCaster caster, in PredictionSettings settings)
        {
            var random = new SplitMix(k_Seed);
            var cases = new Case[k_Targets];
            var gravity = new Vector2(0f, -9.81f);
            int made = 0;
            while (made < cases.Length)
            {
                float x = (float)random.Range(-30.0, 30.0);
                var start = new Vector2(x, Ground(x) + 0.61f);
                double angle = random.Range(30.0, 150.0) * Math.PI / 180.0;
                float speed = (float)random.Range(5.0, 12.0);
                var velocity = new Vector2((float)(speed * Math.Cos(angle)), (float)(speed * Math.Sin(angle)));
                LandingResult forward = LandingSolver.Predict(new LaunchState(start, velocity, gravity), settings, ref caster);
                if (forward.Status != LandingStatus.Landed || forward.ImpactVelocity.Y >= 0f)
                    continue;
                cases[made++] = new Case
                {
                    Launch = new LaunchState(start, Vector2.Zero, gravity),
                    Target = forward.Point,
                    Speed = speed,
                    Time = forward.Time,
                    Apex = Apex(new LaunchState(start, velocity, gravity), settings),
                };
            }
            return cases;
        }

        // The highest step position above the start: the planner's apex is the engine's, which only visits step positions.
        static float Apex(in LaunchState launch, in PredictionSettings settings)
        {
            var integrator = new FixedStepIntegrator(launch, settings);
            var hook = new NoExtraAcceleration();
            float top = 0f;
            while (integrator.Velocity.Y > 0f || integrator.StepCount == 0)
            {
                integrator.Step(ref hook);
                top = Math.Max(top, integrator.Position.Y - launch.Position.Y);
            }
            return top;
        }

        static float Ground(float x) => x < -12f ? 0f : x < -4f ? 1f : x < 4f ? 1f - (x + 4f) / 4f : x < 14f ? -1f : 2f;

        static ReferenceWorld Level()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[]
            {
                new Vector2(-40f, 0f), new Vector2(-12f, 0f), new Vector2(-12f, 1f), new Vector2(-4f, 1f),
                new Vector2(4f, -1f), new Vector2(14f, -1f), new Vector2(14f, 2f), new Vector2(40f, 2f),
            });
            world.AddBox(new Vector2(-7f, 5f), new Vector2(4f, 0.5f), 0f);
            world.AddBox(new Vector2(8f, 4f), new Vector2(3f, 0.6f), 10f);
            world.AddBox(new Vector2(22f, 5.5f), new Vector2(5f, 0.5f), 0f);
            world.BuildIndex();
            return world;
        }
    }
}
