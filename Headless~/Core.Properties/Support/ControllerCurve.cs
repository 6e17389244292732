using System;
using System.Numerics;

namespace Touchdown.Properties
{
    /// <summary>
    /// Independent double-precision path of the analytic and paper models, written from the documented motion rather than
    /// from <c>AnalyticTrajectory</c>. Across gravity the velocity is constant. Along gravity (unit d = g/|g|) the speed u
    /// starts at min(v0·d, terminal) and runs through constant-acceleration phases: |g|·rise while u &lt; 0 (rising) until u = 0,
    /// |g|·fall until u = terminal, then constant. With rise = fall = 1 and no terminal speed this is x0 + v0·t + g·t²/2.
    /// </summary>
    public readonly struct ControllerCurve
    {
        readonly double m_X0, m_Y0, m_AcrossX, m_AcrossY, m_DownX, m_DownY, m_U0, m_Rise, m_Fall, m_Terminal;

        /// <summary>Builds the curve of a valid launch under valid settings.</summary>
        /// <param name="launch">Start, velocity and gravity.</param>
        /// <param name="settings">Multipliers and terminal speed.</param>
        public ControllerCurve(in LaunchState launch, in PredictionSettings settings)
        {
            double gx = launch.Gravity.X * launch.GravityScale, gy = launch.Gravity.Y * launch.GravityScale;
            double g = Math.Sqrt(gx * gx + gy * gy);
            m_X0 = launch.Position.X;
            m_Y0 = launch.Position.Y;
            m_DownX = g > 0 ? gx / g : 0;
            m_DownY = g > 0 ? gy / g : 0;
            double along = launch.Velocity.X * m_DownX + launch.Velocity.Y * m_DownY;
            m_AcrossX = launch.Velocity.X - along * m_DownX;
            m_AcrossY = launch.Velocity.Y - along * m_DownY;
            m_Terminal = g > 0 && settings.TerminalSpeed > 0f ? settings.TerminalSpeed : double.PositiveInfinity; // 0 = no cap
            m_U0 = Math.Min(along, m_Terminal);
            m_Rise = g * settings.RiseGravityMultiplier;
            m_Fall = g * settings.FallGravityMultiplier;
            MaxAcceleration = g * Math.Max(settings.RiseGravityMultiplier, settings.FallGravityMultiplier);
            Speed = Math.Sqrt((double)launch.Velocity.X * launch.Velocity.X + (double)launch.Velocity.Y * launch.Velocity.Y);
            IllConditioned = settings.RiseGravityMultiplier == 0f && m_U0 <= 0 && -m_U0 <= 1e-6 * Speed + 1e-30;
        }

        /// <summary>
        /// True when the path is discontinuous in the launch: with a rise multiplier of 0 a body rising at any speed never
        /// comes down, while one at rest along gravity falls, so a rising speed within float rounding of 0 (or below float's
        /// range) has no stable answer. Properties skip curve comparisons then.
        /// </summary>
        public bool IllConditioned { get; }

        /// <summary>The launch speed before any terminal clamp (world units per second): float code that splits it loses precision relative to it.</summary>
        public double Speed { get; }

        /// <summary>Largest acceleration along the path (world units per second²).</summary>
        public double MaxAcceleration { get; }

        /// <summary>Position and velocity at <paramref name="t"/> seconds.</summary>
        /// <param name="t">Seconds, ≥ 0.</param>
        /// <param name="position">World units.</param>
        /// <param name="velocity">World units per second.</param>
        public void At(double t, out Vector2 position, out Vector2 velocity)
        {
            double s = 0, u = m_U0, left = t;
            if (u < 0 && left > 0)
            {
                double toApex = m_Rise > 0 ? -u / m_Rise : double.PositiveInfinity;
                double dt = Math.Min(left, toApex);
                s += u * dt + 0.5 * m_Rise * dt * dt;
                u = dt >= toApex ? 0 : u + m_Rise * dt;
                left -= dt;
            }
            if (left > 0 && u < m_Terminal)
            {
                double toTerminal = m_Fall > 0 ? (m_Terminal - u) / m_Fall : double.PositiveInfinity;
                double dt = Math.Min(left, toTerminal);
                s += u * dt + 0.5 * m_Fall * dt * dt;
                u = dt >= toTerminal ? m_Terminal : u + m_Fall * dt;
                left -= dt;
            }
            if (left > 0)
                s += u * left;
            position = new Vector2((float)(m_X0 + m_AcrossX * t + s * m_DownX), (float)(m_Y0 + m_AcrossY * t + s * m_DownY));
            velocity = new Vector2((float)(m_AcrossX + u * m_DownX), (float)(m_AcrossY + u * m_DownY));
        }

        /// <summary>A magnitude bound on the terms summed to reach time t, for float-rounding tolerances: |x0| + |v0|·t + a·t².</summary>
        /// <param name="t">Seconds.</param>
        /// <returns>World units.</returns>
        public double Scale(double t) => Math.Abs(m_X0) + Math.Abs(m_Y0) + Speed * t + MaxAcceleration * t * t;
    }
}
