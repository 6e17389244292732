using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The inverse of <see cref="LandingSolver"/>: the launch velocity whose prediction first touches a surface at a chosen
    /// target point, under one <see cref="JumpConstraint"/>. Engine-free, allocation-free and never throws.
    /// <para>
    /// The planner solves on the prediction's own motion model (the fixed-step replay of the engine with damping, speed cap,
    /// rise/fall multipliers and terminal speed, or the analytic curve), starting from the affine closed form
    /// v = (aim − x(τ; 0)) / slope(τ), which is the parabola's v = (d − g·τ²/2)/τ without damping; root finding over the flight
    /// time τ meets the constraint (<c>Documentation~/jump-planner.md</c> derives it). Each candidate is then predicted with
    /// the caller's caster and settings, so the answer is checked against the same probe shape and world as any prediction:
    /// when the contact lies off the target by the probe's own extent (a circle touches before its centre arrives), the aim
    /// point is moved by that offset and solved again; when no launch passes the centre through the target itself, the first
    /// aim is where the centre is when the probe is swept onto the target; when something else is touched first, the other
    /// arc is tried.
    /// </para>
    /// </summary>
    internal static class JumpPlanner
    {
        /// <summary>How close the predicted contact point must come to the target by default (world units).</summary>
        public const float DefaultTolerance = 0.01f;

        /// <summary>Smallest tolerance accepted (world units).</summary>
        public const float MinTolerance = 1e-4f;

        /// <summary>Largest tolerance accepted (world units).</summary>
        public const float MaxTolerance = 1f;

        /// <summary>Most runs of the motion model per plan (each integrates the path once to a trial time, casting nothing).</summary>
        public const int MaxIterations = 20_000;

        /// <summary>
        /// Most predictions per arc: the first aims at the target, later ones correct the aim for the probe's extent
        /// (casts per plan are therefore at most 2 × (this × <see cref="PredictionLimits.MaxCasts(int)"/> of the effective steps + 2),
        /// the 2 being the sweeps that may place the first aim).
        /// </summary>
        public const int MaxPredictionsPerArc = 6;

        /// <summary>A correction must cut the miss to this fraction of the one before, or the arc counts as touching something else first.</summary>
        const float k_Shrink = 0.8f;

        /// <summary>The model is solved to this fraction of the tolerance, so the prediction's own error decides.</summary>
        const float k_SolveFraction = 0.01f;

        /// <summary>Plans the launch velocity that lands the body on <paramref name="target"/>.</summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">Where the body starts, its gravity, gravity scale and damping; its velocity is ignored.</param>
        /// <param name="target">The point on a surface the body should first touch (world units).</param>
        /// <param name="constraint">What is held fixed; see <see cref="JumpConstraint"/>.</param>
        /// <param name="settings">The prediction settings, used unchanged for every prediction of the plan.</param>
        /// <param name="caster">Sweeps the body's probe against the world.</param>
        /// <param name="tolerance">How close the predicted contact point must come to the target (world units), in [<see cref="MinTolerance"/>, <see cref="MaxTolerance"/>].</param>
        /// <returns>The plan; never throws for bad input (see <see cref="JumpPlanStatus"/>).</returns>
        public static JumpPlan Plan<TCaster>(in LaunchState launch, Vector2 target, in JumpConstraint constraint,
            in PredictionSettings settings, ref TCaster caster, float tolerance = DefaultTolerance)
            where TCaster : ISegmentCaster
        {
            if (settings.ValidateMotion() != SettingsProblem.None || !constraint.IsValid || !(tolerance >= MinTolerance && tolerance <= MaxTolerance))
                return JumpPlan.Without(JumpPlanStatus.InvalidSettings);
            var still = new LaunchState(launch.Position, Vector2.Zero, launch.Gravity, launch.GravityScale, launch.LinearDamping);
            if (!still.IsValid || !FiniteMath.IsWithin(target, PredictionLimits.MaxCoordinate))
                return JumpPlan.Without(JumpPlanStatus.InvalidLaunch);
            if (!caster.SupportsProbe)
                return JumpPlan.Without(JumpPlanStatus.UnsupportedProbe);

            var model = new FlightModel(still, settings, MaxIterations);
            int casts = 0;
            bool asked = constraint.HighArc;
            JumpPlan plan = PlanArc(ref model, constraint, asked, target, tolerance, settings, ref caster, ref casts);
            if (plan.Status != JumpPlanStatus.Found && constraint.Fixed == JumpConstraint.Quantity.Speed)
            {
                JumpPlan other = PlanArc(ref model, constraint, !asked, target, tolerance, settings, ref caster, ref casts);
                // The other arc replaces the one asked for when it lands, or when it is the only one that reaches the target at all.
                if (other.Status == JumpPlanStatus.Found || (plan.Status == JumpPlanStatus.Unreachable && other.Status == JumpPlanStatus.Blocked))
                    plan = other;
            }
            return plan.WithCost(casts, model.Evaluations);
        }

        /// <summary>
        /// Solves one arc and checks it by prediction. The first prediction aims the path at the target itself; its contact
        /// point P and body position C give the probe's offset C − P, so the second aims at target + (C − P), which lands
        /// exactly on a flat surface; later ones move the aim by the remaining miss. A contact before the path reaches the aim
        /// that these corrections do not pull onto the target is something else touched first: <see cref="JumpPlanStatus.Blocked"/>.
        /// A path that passes the aim without touching means there is nothing to land on there, and corrections still closing in
        /// when the predictions run out did not come within the tolerance: both <see cref="JumpPlanStatus.Unreachable"/>.
        /// </summary>
        static JumpPlan PlanArc<TCaster>(ref FlightModel model, in JumpConstraint constraint, bool high, Vector2 target, float tolerance,
            in PredictionSettings settings, ref TCaster caster, ref int casts)
            where TCaster : ISegmentCaster
        {
            JumpPlan plan = JumpPlan.Without(JumpPlanStatus.Unreachable);
            Vector2 aim = target;
            double hint = 0.0; // each correction moves the aim a little: search near the last flight time first
            float lastError = float.PositiveInfinity;
            bool timed = constraint.Fixed == JumpConstraint.Quantity.FlightTime;
            for (int attempt = 0; attempt < MaxPredictionsPerArc; attempt++)
            {
                float accuracy = Math.Max(k_SolveFraction * tolerance, Resolution(aim));
                if (!ArcSearch.TrySolve(ref model, constraint, high, aim, accuracy, hint, out Vector2 velocity, out double time))
                {
                    // The centre cannot pass through the target itself (beyond this speed's reach, a jump of the path, over the
                    // cap), yet it never needs to: aim where the centre is when the probe touches the target, lowered onto it
                    // along gravity, or else moved straight at it from the launch (a ceiling, a wall, a fast shot).
                    Vector2 toward = model.Start - target;
                    float distance = Math.Min(toward.Length(), k_TouchSweep);
                    if (attempt != 0 || !(TryTouchOffset(ref caster, target, target + k_TouchSweep * model.Gravity.Up, settings, constraint, ref casts, out Vector2 offset)
                        || (distance > 0f && TryTouchOffset(ref caster, target, target + distance / toward.Length() * toward, settings, constraint, ref casts, out offset))))
                        return plan;
                    aim = target + offset;
                    accuracy = Math.Max(k_SolveFraction * tolerance, Resolution(aim));
                    if (!ArcSearch.TrySolve(ref model, constraint, high, aim, accuracy, hint, out velocity, out time))
                        return plan;
                }
                hint = time;

                LandingResult landing = LandingSolver.Predict(model.With(velocity), settings, ref caster);
                casts += landing.CastCount;
                bool touched = landing.Status == LandingStatus.Landed || landing.Status == LandingStatus.StartedInside;
                float miss = touched ? Vector2.Distance(landing.Point, target) : float.PositiveInfinity;
                // A fixed flight time must hold too: off by as long as the body takes to cover the tolerance at impact.
                float late = timed ? Math.Abs(landing.Time - (float)time) * Math.Max(1f, landing.ImpactVelocity.Length()) : 0f;
                float error = Math.Max(miss, late);
                if (landing.Status == LandingStatus.Landed && error <= tolerance)
                    return new JumpPlan(JumpPlanStatus.Found, velocity, landing, high, miss, 0, 0);

                bool first = landing.Status == LandingStatus.StartedInside
                    || (landing.Status == LandingStatus.Landed && landing.Time <= time + model.Step);
                if (!first)
                    return attempt == 0 ? new JumpPlan(JumpPlanStatus.Unreachable, velocity, landing, high, miss, 0, 0) : plan;
                plan = new JumpPlan(JumpPlanStatus.Blocked, velocity, landing, high, miss, 0, 0);
                if (landing.Status == LandingStatus.StartedInside || (attempt > 0 && error > k_Shrink * lastError))
                    return plan;

                // The body's offset from its contact point, C − P, put on the target; with a free flight time, later
                // attempts move the aim by the miss instead, which also absorbs a contact made before the aim is reached.
                aim = attempt == 0 || timed ? target + (landing.CenterOfMass - landing.Point) : aim + (target - landing.Point);
                lastError = error;
            }
            // Still closing in when the predictions ran out: not blocked, only not within the tolerance.
            return new JumpPlan(JumpPlanStatus.Unreachable, plan.Velocity, plan.Landing, high, plan.Miss, 0, 0);
        }

        /// <summary>
        /// The body's offset C − P from its contact point when its probe is swept from <paramref name="from"/> straight onto
        /// <paramref name="target"/> with the prediction's skin (one cast). False when the sweep starts inside something, hits
        /// nothing, or touches farther from the target than the probe's own extent (something else lies in the way).
        /// </summary>
        static bool TryTouchOffset<TCaster>(ref TCaster caster, Vector2 target, Vector2 from, in PredictionSettings settings,
            in JumpConstraint constraint, ref int casts, out Vector2 offset)
            where TCaster : ISegmentCaster
        {
            offset = Vector2.Zero;
            float time = constraint.Fixed == JumpConstraint.Quantity.FlightTime ? constraint.Value : 0f; // moving terrain: a guess
            casts++;
            if (!caster.Cast(new SweepQuery(from, target, settings.ContactOffset, false, time, time), out CastHit hit) || hit.StartedInside)
                return false;
            offset = hit.CenterOfMass - hit.Point;
            return Vector2.Distance(hit.Point, target) <= offset.Length() && offset.Length() < k_TouchSweep;
        }

        /// <summary>Longest sweep of <see cref="TryTouchOffset"/>: more than any character probe's extent (world units).</summary>
        const float k_TouchSweep = 4f;

        /// <summary>A few float steps at the aim's magnitude: the model cannot place a path more finely than that.</summary>
        static float Resolution(Vector2 point) => 8f * 1.2e-7f * Math.Max(1f, Math.Max(Math.Abs(point.X), Math.Abs(point.Y)));
    }
}
