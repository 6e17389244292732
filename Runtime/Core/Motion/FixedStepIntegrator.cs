using System;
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

        /// <summary>Set when a step scaled the velocity to the translation cap (<see cref="PredictionSettings.MaxTranslationSpeed"/>); cleared by the caller.</summary>
        public bool Clamped;

        readonly ControllerGravity m_Gravity;
        readonly Vector2 m_RiseAcceleration;
        readonly Vector2 m_FallAcceleration;
        readonly bool m_HasTerminalSpeed;
        readonly float m_Step;
        readonly float m_DampingFactor;
        readonly float m_MaxSpeed;
        readonly bool m_Plain;
        readonly double m_MaxAcceleration;
        readonly double m_MaxAccelerationL1;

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
            Clamped = false;
            m_Plain = m_DampingFactor == 1f && !m_HasTerminalSpeed && m_Gravity.RiseMultiplier >= 0f && m_Gravity.FallMultiplier >= 0f;
            m_MaxAcceleration = System.Math.Max(Length(m_RiseAcceleration), Length(m_FallAcceleration));
            m_MaxAccelerationL1 = System.Math.Max(FiniteMath.LengthL1(m_RiseAcceleration), FiniteMath.LengthL1(m_FallAcceleration));
        }

        /// <summary>
        /// Whether every step is v ← v + h·a, x ← x + h·v with a the rise or fall acceleration alone: no damping, no
        /// terminal speed, multipliers that never turn the acceleration against gravity (so the speed along gravity only
        /// grows, and |v| over a run of steps is largest at one of its ends). The caller adds: no hook, no cap reached.
        /// </summary>
        public bool HasPlainRecurrence => m_Plain;

        /// <summary>
        /// How a run of <paramref name="steps"/> plain steps (<see cref="HasPlainRecurrence"/>, no hook, no cap) from
        /// <paramref name="start"/>, entered with velocity <paramref name="startVelocity"/> and left with
        /// <paramref name="endVelocity"/>, bends (<see cref="PathBend"/>), taken from the recurrence instead of the samples.
        /// <para>
        /// In float, with u = 2⁻²⁴ per rounding and per component: x_{k+1} = x_k + fl(h·v_{k+1}) + r (|r| ≤ u·|x_{k+1}|), the
        /// product off h·v_{k+1} by at most u·h·|v_{k+1}|, and v_{k+1} = v_k + fl(h·a) + s (|s| ≤ u·|v_{k+1}|, |fl(h·a)| ≤ h·|a|·(1 + u);
        /// the damping factor is 1 and the zero hook adds nothing, both exact). So the second difference is h·fl(h·a) plus
        /// at most R = u·(h·(2·|v_{k+1}| + |v_k|) + |x_{k+1}| + |x_k|), in 1-norms for the error vector: at most
        /// h²·A·(1 + u) + u·(3·h·V + 2·X) with A the larger acceleration, V ≥ every |v|₁ and X ≥ every |x|₁ of the run.
        /// V is the larger end speed plus one step's change (|v| is largest at an end, up to rounding), X the start plus the
        /// run's travel. The size is returned with slack 2⁻¹⁹ on the first term and 4u on the second: more than the float
        /// rounding of the bound and of its later use (<see cref="BlockSearch.LargestBend"/> carries the same). A product
        /// that underflows (a subnormal h·a) is off by at most 2⁻¹⁴⁹ absolutely, far below the 10⁻⁶ every conservative
        /// inflation adds on top (<see cref="BlockSearch"/>).
        /// </para>
        /// <para>
        /// Direction: a is the rise or the fall acceleration, both g times a multiplier ≥ 0 rounded to float, so
        /// a = λ·a_max + (at most 2u·|a_max|₁) with λ in [0, 1] and a_max the longer of the two; h·fl(h·a) is h²·a within
        /// u·h²·|a|₁. The axis is h²·a_max rounded to float (u·h²·|a_max|₁ more) and the spread R plus 8u·h²·|a_max|₁.
        /// </para>
        /// </summary>
        public PathBend PlainBend(Vector2 start, Vector2 startVelocity, Vector2 endVelocity, int steps)
        {
            double h = m_Step;
            double speed = System.Math.Max(FiniteMath.LengthL1(startVelocity), FiniteMath.LengthL1(endVelocity)) + h * m_MaxAccelerationL1;
            double reach = FiniteMath.LengthL1(start) + (steps + 1) * h * speed;
            const double firstSlack = 1.0 + 1.0 / (1 << 19);
            const double roundingSlack = 1.0 / (1 << 22);
            double rounding = roundingSlack * (3.0 * h * speed + 2.0 * reach);
            Vector2 longer = Length(m_RiseAcceleration) >= Length(m_FallAcceleration) ? m_RiseAcceleration : m_FallAcceleration;
            var axis = new Vector2((float)(h * h * longer.X), (float)(h * h * longer.Y));
            return new PathBend(
                h * h * m_MaxAcceleration * firstSlack + rounding,
                axis,
                rounding + 2.0 * roundingSlack * h * h * m_MaxAccelerationL1);
        }

        /// <summary>
        /// <see cref="Step"/> without a hook, <paramref name="count"/> times, writing the positions and velocities to
        /// <paramref name="positions"/>[<paramref name="first"/> …] and <paramref name="velocities"/>[…]: the same float operations in
        /// the same order, on locals rather than on the fields, so the search's sampling loop keeps the state in registers.
        /// Stops after the first sample beyond <paramref name="limit"/> or with a non-finite velocity, and returns how many
        /// samples before it stayed inside (the state is then that sample's, as after <see cref="Step"/>).
        /// </summary>
        public int StepUnhooked(Span<Vector2> positions, Span<Vector2> velocities, int first, int count, float limit)
        {
            float h = m_Step, damping = m_DampingFactor, maxSquared = m_MaxSpeed * m_MaxSpeed;
            float downX = m_Gravity.Down.X, downY = m_Gravity.Down.Y;
            float px = Position.X, py = Position.Y, vx = Velocity.X, vy = Velocity.Y;
            int inside = count;
            for (int j = 0; j < count; j++)
            {
                bool rising = vx * downX + vy * downY < 0f;
                Vector2 a = rising ? m_RiseAcceleration : m_FallAcceleration;
                // + 0f as Step adds the zero hook: it turns −0 into +0 exactly as Step's vector sum does.
                float ax = a.X + 0f, ay = a.Y + 0f;
                vx = (vx + h * ax) * damping;
                vy = (vy + h * ay) * damping;
                if (m_HasTerminalSpeed)
                {
                    Vector2 clamped = m_Gravity.ClampToTerminal(new Vector2(vx, vy));
                    vx = clamped.X;
                    vy = clamped.Y;
                }

                float speedSquared = vx * vx + vy * vy;
                if (speedSquared > maxSquared)
                {
                    float scale = m_MaxSpeed / (float)System.Math.Sqrt(speedSquared);
                    vx *= scale;
                    vy *= scale;
                    Clamped = true;
                }

                px += h * vx;
                py += h * vy;
                positions[first + j] = new Vector2(px, py);
                velocities[first + j] = new Vector2(vx, vy);
                if (!(System.Math.Abs(px) <= limit && System.Math.Abs(py) <= limit && vx - vx == 0f && vy - vy == 0f))
                {
                    inside = j;
                    count = j + 1;
                    break;
                }
            }

            Position = new Vector2(px, py);
            Velocity = new Vector2(vx, vy);
            StepCount += count;
            return inside;
        }

        static double Length(Vector2 v) => System.Math.Sqrt((double)v.X * v.X + (double)v.Y * v.Y);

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
            {
                v *= m_MaxSpeed / (float)System.Math.Sqrt(speedSquared);
                Clamped = true;
            }

            Velocity = v;
            Position += h * v;
            StepCount++;
        }
    }
}
