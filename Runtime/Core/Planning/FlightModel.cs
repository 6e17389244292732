using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The prediction's own motion model, run without casting, as the planner's function of the launch velocity: where the
    /// body is at time τ and how high it climbs. The fixed-step model replays <see cref="FixedStepIntegrator"/> (damping,
    /// speed cap, rise/fall multipliers, terminal speed) and places τ on the straight segment of its step, exactly as the
    /// engine moves; the analytic and paper models use <see cref="AnalyticTrajectory"/>. Every run counts against
    /// <see cref="Budget"/>, so a plan's work is bounded.
    /// </summary>
    internal partial struct FlightModel
    {
        readonly LaunchState m_Launch;
        readonly PredictionSettings m_Settings;
        readonly bool m_FixedStep;
        readonly bool m_Linear;
        readonly double m_Step;
        readonly double m_DampingFactor;
        readonly int m_Steps;
        readonly float m_SpeedLimit;
        readonly ControllerGravity m_Gravity;

        /// <summary>Model runs done so far.</summary>
        public int Evaluations;

        /// <summary>Model runs allowed in total; once spent, every solve fails.</summary>
        public int Budget;

        /// <summary>
        /// Set by a failed <see cref="TrySolve"/> whose aim lies in a jump of the path: its velocity is then the launch at the
        /// jump's edge, whose path passes as close to the aim as any does at that time (the rest of the plan may still use it,
        /// since only the prediction decides whether the target is touched).
        /// </summary>
        public bool Nearest;

        public FlightModel(in LaunchState launch, in PredictionSettings settings, int budget)
        {
            m_Launch = new LaunchState(launch.Position, Vector2.Zero, launch.Gravity, launch.GravityScale, launch.LinearDamping);
            m_Settings = settings;
            m_FixedStep = settings.Model == MotionModel.FixedStep;
            m_Step = settings.ActiveStep;
            m_Steps = settings.EffectiveSteps;
            m_Gravity = new ControllerGravity(launch, settings);
            m_Linear = settings.IsPlainGravity || m_Gravity.Magnitude == 0f;
            m_DampingFactor = m_FixedStep ? 1.0 / (1.0 + settings.FixedDeltaTime * (double)launch.LinearDamping) : 1.0;
            // The engine caps the velocity after the first step's gravity and damping, v₁ = cap(r·(v₀ + h·a)), so a launch a
            // little over the cap still reaches paths no slower launch does; yet every path's v₁ (|v₁| ≤ cap) is also the first
            // velocity of v₀ = v₁/r − h·a, no faster than cap/r + h·|a| (see Canonical): anything beyond is that one in disguise.
            m_SpeedLimit = m_FixedStep
                ? (float)Math.Min(settings.MaxTranslationSpeed * (1.0 + settings.FixedDeltaTime * (double)launch.LinearDamping)
                    + settings.FixedDeltaTime * (double)m_Gravity.MaxAcceleration, PredictionLimits.MaxSpeed)
                : PredictionLimits.MaxSpeed;
            Evaluations = 0;
            Budget = budget;
            Nearest = false;
        }

        public Vector2 Start => m_Launch.Position;

        public ControllerGravity Gravity => m_Gravity;

        /// <summary>Length of one step of the active model (seconds).</summary>
        public double Step => m_Step;

        /// <summary>Seconds the prediction searches: the effective steps × the step.</summary>
        public double Window => m_Steps * m_Step;

        /// <summary>Fastest launch the planner may return (world units per second).</summary>
        public float SpeedLimit => m_SpeedLimit;

        public bool Exhausted => Evaluations >= Budget;

        /// <summary>The launch state of a planned velocity: the given launch with <paramref name="velocity"/>.</summary>
        public LaunchState With(Vector2 velocity) =>
            new LaunchState(m_Launch.Position, velocity, m_Launch.Gravity, m_Launch.GravityScale, m_Launch.LinearDamping);

        /// <summary>
        /// Body position at <paramref name="time"/> (0 &lt; time ≤ <see cref="Window"/>) after a launch with
        /// <paramref name="velocity"/>. Fixed-step: after n = ⌈τ/h⌉ steps, x(τ) = x_{n−1} + f·(x_n − x_{n−1}) with
        /// f = τ/h − (n − 1), the straight segment the engine moves along during step n.
        /// </summary>
        bool TryPositionAt(Vector2 velocity, double time, out Vector2 position)
        {
            Evaluations++;
            if (!m_FixedStep)
            {
                position = new AnalyticTrajectory(With(velocity), m_Settings).PositionAt((float)time);
                return FiniteMath.IsWithin(position, PredictionLimits.MaxCoordinate);
            }

            int n = Math.Max(1, Math.Min(m_Steps, (int)Math.Ceiling(time / m_Step - 1e-9)));
            var integrator = new FixedStepIntegrator(With(velocity), m_Settings);
            var hook = new NoExtraAcceleration();
            Vector2 previous = integrator.Position;
            for (int i = 0; i < n; i++)
            {
                previous = integrator.Position;
                integrator.Step(ref hook);
            }
            float f = (float)Math.Max(0.0, Math.Min(1.0, time / m_Step - (n - 1)));
            position = previous + f * (integrator.Position - previous);
            return FiniteMath.IsWithin(position, PredictionLimits.MaxCoordinate);
        }

        /// <summary>
        /// The launch the engine cannot tell from <paramref name="velocity"/> that is not capped itself: a launch whose first step
        /// is capped, v₁ = cap(r·(v₀ + h·a)), moves exactly as v₀′ = v₁/r − h·a(v₀′), whose first step lands on v₁ uncapped
        /// (the multiplier in a follows v₀′'s own direction, so both are tried and the one that steps to v₁ kept). Every path
        /// then has one launch, and the speed of a plan is the least that flies it. Other launches are returned unchanged.
        /// </summary>
        Vector2 Canonical(Vector2 velocity)
        {
            if (!m_FixedStep || !(velocity.LengthSquared() > m_Settings.MaxTranslationSpeed * m_Settings.MaxTranslationSpeed))
                return velocity;
            var hook = new NoExtraAcceleration();
            var integrator = new FixedStepIntegrator(With(velocity), m_Settings);
            integrator.Step(ref hook);
            Vector2 first = integrator.Velocity;
            float grow = (float)(1.0 + m_Settings.FixedDeltaTime * (double)m_Launch.LinearDamping);
            float h = m_Settings.FixedDeltaTime;
            Vector2 best = velocity;
            for (int pass = 0; pass < 2; pass++)
            {
                Vector2 guess = first * grow - h * (pass == 0 ? m_Gravity.AccelerationFor(velocity) : m_Gravity.AccelerationFor(-velocity));
                Vector2 candidate = first * grow - h * m_Gravity.AccelerationFor(guess);
                var check = new FixedStepIntegrator(With(candidate), m_Settings);
                check.Step(ref hook);
                if (Vector2.Distance(check.Velocity, first) <= 1e-6f * Math.Max(1f, first.Length()) && candidate.Length() < best.Length())
                    best = candidate;
            }
            return best;
        }

        /// <summary>
        /// ∂x(τ)/∂v₀ of the model without controller tweaks and below the cap, where the path is affine in the launch velocity.
        /// Each step multiplies the velocity by r = 1/(1 + h·c), so v_k depends on v₀ through r^k and
        /// x_n = x₀ + h·Σ_{k=1..n} v_k gives ∂x(τ)/∂v₀ = h·(Σ_{k=1..n−1} r^k + f·r^n). Analytic: x = x₀ + v₀τ + gτ²/2, slope τ.
        /// </summary>
        internal double Slope(double time)
        {
            if (!m_FixedStep)
                return time;
            int n = Math.Max(1, (int)Math.Ceiling(time / m_Step - 1e-9));
            double f = Math.Max(0.0, Math.Min(1.0, time / m_Step - (n - 1)));
            double r = m_DampingFactor;
            double sum = r < 1.0 ? r * (1.0 - Math.Pow(r, n - 1)) / (1.0 - r) : n - 1;
            return m_Step * (sum + f * Math.Pow(r, n));
        }

        bool TryMiss(Vector2 velocity, Vector2 aim, double time, out Vector2 miss)
        {
            miss = default;
            if (Exhausted || !TryPositionAt(velocity, time, out Vector2 position))
                return false;
            miss = position - aim;
            return true;
        }

        /// <summary>
        /// Highest point of the path above the launch, measured against gravity (world units): the top step position of the
        /// fixed-step model (the engine's body is only ever at step positions), u₀²/(2·g·rise) for the analytic curve with
        /// u₀ the launch speed against gravity. +∞ when the body never stops rising within the window; NaN once the budget is spent.
        /// </summary>
        public double Apex(Vector2 velocity)
        {
            if (Exhausted)
                return double.NaN;
            Evaluations++;
            Vector2 up = m_Gravity.Up;
            double rise = m_Gravity.Magnitude * (double)m_Gravity.RiseMultiplier;
            if (!m_FixedStep)
            {
                double u = Vector2.Dot(velocity, up);
                return u <= 0.0 ? 0.0 : rise > 0.0 ? u * u / (2.0 * rise) : double.PositiveInfinity;
            }

            var integrator = new FixedStepIntegrator(With(velocity), m_Settings);
            var hook = new NoExtraAcceleration();
            double top = 0.0;
            for (int i = 0; i < m_Steps; i++)
            {
                integrator.Step(ref hook);
                top = Math.Max(top, Vector2.Dot(integrator.Position - m_Launch.Position, up));
                if (Vector2.Dot(integrator.Velocity, up) <= 0f)
                    return top;
            }
            return double.PositiveInfinity; // still rising when the window ends
        }
    }
}
