using System.Numerics;
using System.Runtime.CompilerServices;

namespace Touchdown
{
    /// <summary>
    /// Replays Unity's Physics2D integration of a free body one fixed step h at a time, in the order Box2D v2.4's
    /// <c>b2Island::Solve</c> uses (see <c>Documentation~/how-it-works.md</c>):
    /// <code>
    ///   v ← (v + h·a) · 1/(1 + h·c)        a = controller gravity + hook acceleration, c = linear damping
    ///   v ← clamp(v) to the terminal speed  (controller extra; off by default)
    ///   if |h·v| &gt; h·vmax:  v ← v·vmax/|v|  (Physics2D.maxTranslationSpeed; the slowdown persists)
    ///   x ← x + h·v                         (symplectic Euler: the new velocity moves the body)
    /// </code>
    /// Between two steps the body moves on a straight line, so the segments x_{n−1} → x_n are the engine's path (to float
    /// rounding: Box2D also folds in mass and inverse mass, and Unity's native build is not public).
    /// With c = 0 and no cap the positions have the closed form x_n = x0 + t·(v0 + g·h/2) + g·t²/2 at t = n·h.
    /// Arithmetic is in float, like the engine.
    /// </summary>
    internal struct FixedStepIntegrator
    {
        /// <summary>Body position after <see cref="StepCount"/> steps (world units).</summary>
        public Vector2 Position;

        /// <summary>Body velocity after <see cref="StepCount"/> steps: the velocity it moved with during the last step (world units per second).</summary>
        public Vector2 Velocity;

        /// <summary>Steps taken so far.</summary>
        public int StepCount;

        readonly ControllerGravity m_Gravity;
        readonly Vector2 m_RiseAcceleration;
        readonly Vector2 m_FallAcceleration;
        readonly bool m_HasTerminalSpeed;
        readonly float m_Step;
        readonly float m_DampingFactor;
        readonly float m_MaxSpeed;

        /// <summary>Starts at the launch state.</summary>
        /// <param name="launch">Position, velocity, gravity, gravityScale and damping.</param>
        /// <param name="settings">Supplies h (<see cref="PredictionSettings.FixedDeltaTime"/>), the speed cap and the controller gravity tweaks.</param>
        public FixedStepIntegrator(in LaunchState launch, in PredictionSettings settings)
        {
            Position = launch.Position;
            Velocity = launch.Velocity;
            StepCount = 0;
            m_Gravity = new ControllerGravity(launch, settings);
            m_RiseAcceleration = m_Gravity.Gravity * m_Gravity.RiseMultiplier; // what AccelerationFor returns, once
            m_FallAcceleration = m_Gravity.Gravity * m_Gravity.FallMultiplier;
            m_HasTerminalSpeed = m_Gravity.TerminalSpeed < float.PositiveInfinity; // +∞ never clamps
            m_Step = settings.FixedDeltaTime;
            m_DampingFactor = 1f / (1f + settings.FixedDeltaTime * launch.LinearDamping); // Box2D multiplies by this reciprocal
            m_MaxSpeed = settings.MaxTranslationSpeed;
        }

        /// <summary>The step h (seconds).</summary>
        public float StepSize => m_Step;

        /// <summary>Seconds simulated so far: <see cref="StepCount"/> × h.</summary>
        public float Time
        {
            // Inlined, so that a hook which ignores the time (NoExtraAcceleration) costs no call per step.
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get => (float)(StepCount * (double)m_Step);
        }

        /// <summary>Advances one fixed step.</summary>
        /// <typeparam name="THook">The extra-acceleration hook (a struct; never boxed).</typeparam>
        /// <param name="hook">Asked for extra acceleration at the start of the step.</param>
        [MethodImpl(MethodImplOptions.AggressiveInlining)] // the innermost loop of every fixed-step search
        public void Step<THook>(ref THook hook) where THook : struct, IAccelerationHook
        {
            // The same float operations as ControllerGravity.AccelerationFor / ClampToTerminal and Vector2.LengthSquared,
            // spelled out in scalars: once per simulated step, on the search's critical path.
            float h = m_Step;
            Vector2 down = m_Gravity.Down;
            bool rising = Velocity.X * down.X + Velocity.Y * down.Y < 0f;
            Vector2 acceleration = (rising ? m_RiseAcceleration : m_FallAcceleration) + hook.GetAcceleration(Time, Position, Velocity);
            Vector2 v = (Velocity + h * acceleration) * m_DampingFactor;
            if (m_HasTerminalSpeed)
                v = m_Gravity.ClampToTerminal(v);

            // Box2D clamps the translation of the step, h·|v| ≤ h·vmax, by scaling the velocity itself.
            float speedSquared = v.X * v.X + v.Y * v.Y;
            if (speedSquared > m_MaxSpeed * m_MaxSpeed)
                v *= m_MaxSpeed / (float)System.Math.Sqrt(speedSquared);

            Velocity = v;
            Position += h * v;
            StepCount++;
        }
    }
}
