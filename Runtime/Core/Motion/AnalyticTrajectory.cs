using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The closed-form path of the analytic and paper models, evaluated at any time t ≥ 0.
    /// <para>
    /// Plain gravity is the paper's equations (3)–(4) as a vector: x(t) = x0 + v0·t + g·t²/2, v(t) = v0 + g·t.
    /// With controller tweaks the motion splits into the part across gravity (constant velocity) and the part along it,
    /// which runs through up to three phases with constant acceleration each:
    /// rising at g·rise until the along-gravity speed u reaches 0, falling at g·fall until u reaches the terminal speed,
    /// then constant u. A launch already faster than the terminal speed starts clamped to it.
    /// </para>
    /// </summary>
    internal readonly struct AnalyticTrajectory
    {
        readonly Vector2 m_Start;
        readonly Vector2 m_Velocity;
        readonly ControllerGravity m_Gravity;
        readonly bool m_Plain;

        // Along/across decomposition, used only with controller tweaks.
        readonly Vector2 m_Across;
        readonly double m_AlongStart;

        /// <summary>Creates the path of <paramref name="launch"/> under the controller gravity of <paramref name="settings"/>.</summary>
        /// <param name="launch">Start position, velocity and gravity.</param>
        /// <param name="settings">Supplies terminal speed and rise/fall multipliers.</param>
        public AnalyticTrajectory(in LaunchState launch, in PredictionSettings settings)
        {
            m_Start = launch.Position;
            m_Velocity = launch.Velocity;
            m_Gravity = new ControllerGravity(launch, settings);
            m_Plain = settings.IsPlainGravity || m_Gravity.Magnitude == 0f;
            float along = Vector2.Dot(launch.Velocity, m_Gravity.Down);
            m_Across = launch.Velocity - along * m_Gravity.Down;
            m_AlongStart = System.Math.Min(along, m_Gravity.TerminalSpeed);
        }

        /// <summary>Largest acceleration along the path (world units per second²): bounds the chord error |a|·Δt²/8.</summary>
        public float MaxAcceleration => m_Plain ? m_Gravity.Magnitude : m_Gravity.MaxAcceleration;

        /// <summary>The gravity the path was built with.</summary>
        public ControllerGravity Gravity => m_Gravity;

        /// <summary>Position at <paramref name="time"/> seconds after the launch (world units).</summary>
        /// <param name="time">Seconds, ≥ 0.</param>
        /// <returns>The point on the curve.</returns>
        public Vector2 PositionAt(float time)
        {
            if (m_Plain)
                return m_Start + m_Velocity * time + 0.5f * time * time * m_Gravity.Gravity;
            AlongGravity(time, out double travelled, out _);
            return m_Start + m_Across * time + (float)travelled * m_Gravity.Down;
        }

        /// <summary>Velocity at <paramref name="time"/> seconds after the launch (world units per second).</summary>
        /// <param name="time">Seconds, ≥ 0.</param>
        /// <returns>The curve's tangent velocity.</returns>
        public Vector2 VelocityAt(float time)
        {
            if (m_Plain)
                return m_Velocity + time * m_Gravity.Gravity;
            AlongGravity(time, out _, out double speed);
            return m_Across + (float)speed * m_Gravity.Down;
        }

        /// <summary>Distance travelled along gravity and the speed along it after <paramref name="time"/>, phase by phase.</summary>
        void AlongGravity(float time, out double travelled, out double speed)
        {
            double g = m_Gravity.Magnitude;
            double rise = g * m_Gravity.RiseMultiplier;
            double fall = g * m_Gravity.FallMultiplier;
            double terminal = m_Gravity.TerminalSpeed;
            double remaining = time;
            double u = m_AlongStart;
            double s = 0.0;

            if (u < 0.0)
            {
                double apexIn = rise > 0.0 ? -u / rise : double.PositiveInfinity;
                double dt = System.Math.Min(remaining, apexIn);
                s += u * dt + 0.5 * rise * dt * dt;
                u = dt < apexIn ? u + rise * dt : 0.0;
                remaining -= dt;
            }
            if (remaining > 0.0 && u < terminal)
            {
                double terminalIn = fall > 0.0 ? (terminal - u) / fall : double.PositiveInfinity;
                double dt = System.Math.Min(remaining, terminalIn);
                s += u * dt + 0.5 * fall * dt * dt;
                u = dt < terminalIn ? u + fall * dt : terminal;
                remaining -= dt;
            }
            if (remaining > 0.0)
                s += u * remaining;

            travelled = s;
            speed = u;
        }
    }
}
