using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// The forward solver's round trip: a random launch is predicted first, its contact point becomes the target, and the
    /// planner must find a velocity that lands there under a constraint the random launch itself meets (its speed, its
    /// flight time, its apex), so a solution is known to exist. Every found plan is then predicted again, independently of the
    /// planner, and the constraint is checked (the apex by a from-scratch replay of the recurrence). Fixed seeds; set
    /// TOUCHDOWN_PLANNER_SEED to run a fresh one and TOUCHDOWN_PLANNER_CASES for a longer run.
    /// </summary>
    public class JumpPlannerRoundTripTests
    {
        const int k_DefaultCases = 2000;
        const int k_DefaultSeed = 20261218;

        /// <summary>
        /// Share of round trips that must be found: 1954 of 2000 with the default seed. The others end Blocked
        /// or Unreachable, never with a wrong answer. Causes seen: a box probe meeting a face or a corner flat on, where its
        /// contact point is not where the aim moves it; a curved surface under a fixed flight time; a constrained speed above
        /// the speed cap (a launch the engine rescales at the first step, so no launch of exactly that speed stays distinct);
        /// the aim in a jump of the fixed-step path (rise ≠ fall multipliers switch at a step). Every one is printed.
        /// </summary>
        const double k_RequiredFound = 0.95;

        enum Kind { Speed, Time, Apex }

        static int EnvInt(string name, int fallback) =>
            int.TryParse(Environment.GetEnvironmentVariable(name), out int value) ? value : fallback;

        static PredictionSettings RandomSettings(Random random, bool analytic)
        {
            var s = PredictionSettings.Default;
            if (analytic)
            {
                s.Model = MotionModel.Analytic;
                return s;
            }
            if (random.Next(2) == 0)
            {
                s.RiseGravityMultiplier = 0.6f + 0.8f * (float)random.NextDouble();
                s.FallGravityMultiplier = 1f + 1.5f * (float)random.NextDouble();
            }
            if (random.Next(3) == 0)
                s.TerminalSpeed = 6f + 10f * (float)random.NextDouble();
            if (random.Next(4) == 0)
                s.MaxTranslationSpeed = 12f + 6f * (float)random.NextDouble();
            return s;
        }

        [Test]
        public void RoundTrip_RandomTargetsOnReferenceLevel_LandWithinTolerance()
        {
            int seed = EnvInt("TOUCHDOWN_PLANNER_SEED", k_DefaultSeed);
            int cases = EnvInt("TOUCHDOWN_PLANNER_CASES", k_DefaultCases);
            var random = new Random(seed);
            int tried = 0, found = 0, iterations = 0, casts = 0, mostIterations = 0;
            string firstFailure = null;

            while (tried < cases)
            {
                bool analytic = random.Next(4) == 0;
                PredictionSettings settings = RandomSettings(random, analytic);
                var caster = new ReferenceCaster(PlanningLevel.World, PlanningLevel.Probe(random));
                float damping = !analytic && random.Next(2) == 0 ? (float)random.NextDouble() * 1.5f : 0f;
                float scale = 0.5f + 1.5f * (float)random.NextDouble();
                double angle = (20 + 140 * random.NextDouble()) * Math.PI / 180;
                float speed = 3f + 11f * (float)random.NextDouble();
                var truth = new Vector2((float)(speed * Math.Cos(angle)), (float)(speed * Math.Sin(angle)));
                var launch = new LaunchState(PlanningLevel.Launch(random), truth, PlanningLevel.Gravity, scale, damping);

                LandingResult forward = LandingSolver.Predict(launch, settings, ref caster);
                if (forward.Status != LandingStatus.Landed)
                    continue;
                Vector2 target = forward.Point;
                Kind kind = (Kind)random.Next(3);
                if (kind == Kind.Apex && (analytic || Vector2.Dot(forward.ImpactVelocity, PlanningLevel.Gravity) <= 0f))
                    kind = Kind.Time; // an apex constraint plans the descending root; this launch touched while rising
                double apex = kind == Kind.Apex ? PlanningLevel.Apex(truth, settings, launch) : 0;
                JumpConstraint constraint = kind == Kind.Speed ? JumpConstraint.Speed(speed, random.Next(2) == 0)
                    : kind == Kind.Time ? JumpConstraint.FlightTime(forward.Time)
                    : JumpConstraint.ApexHeight((float)apex);
                tried++;

                JumpPlan plan = JumpPlanner.Plan(launch, target, constraint, settings, ref caster);
                iterations += plan.Iterations;
                mostIterations = Math.Max(mostIterations, plan.Iterations);
                casts += plan.Casts;
                string context = $"seed {seed} case {tried}: {kind} {constraint.Value} model {settings.Model} probe {caster.Probe.Kind} " +
                    $"launch {launch.Position} truth {truth} target {target} → {plan.Status} v {plan.Velocity} miss {plan.Miss}";
                if (plan.Status != JumpPlanStatus.Found)
                {
                    firstFailure ??= context;
                    TestContext.WriteLine($"not found: {context} rise {settings.RiseGravityMultiplier} fall {settings.FallGravityMultiplier} " +
                        $"terminal {settings.TerminalSpeed} cap {settings.MaxTranslationSpeed} damping {damping} landing {plan.Landing.Point} surface {plan.Landing.SurfaceId}");
                    Assert.That(plan.Status, Is.EqualTo(JumpPlanStatus.Blocked).Or.EqualTo(JumpPlanStatus.Unreachable), context);
                    continue;
                }
                found++;

                // Independent replay: the planned velocity, predicted again, lands on the target and meets the constraint.
                LandingResult replay = LandingSolver.Predict(new LaunchState(launch.Position, plan.Velocity, launch.Gravity, scale, damping), settings, ref caster);
                Assert.That(replay.Status, Is.EqualTo(LandingStatus.Landed), context);
                Assert.That(Vector2.Distance(replay.Point, target), Is.LessThanOrEqualTo(JumpPlanner.DefaultTolerance), context);
                if (kind == Kind.Speed)
                    Assert.That(plan.Velocity.Length(), Is.EqualTo(speed).Within(1e-4 * speed + 1e-5), context);
                else if (kind == Kind.Time)
                    Assert.That(replay.Time, Is.EqualTo(forward.Time).Within(settings.ActiveStep), context);
                else
                    Assert.That(PlanningLevel.Apex(plan.Velocity, settings, launch), Is.EqualTo(apex).Within(1e-3 * Math.Max(1, apex)), context);
            }

            TestContext.WriteLine($"seed {seed}: {found}/{tried} found, {(double)iterations / tried:F0} model runs (at most {mostIterations}) and {(double)casts / tried:F1} casts per plan");
            Assert.That(found, Is.GreaterThanOrEqualTo(k_RequiredFound * tried), firstFailure);
        }
    }
}
