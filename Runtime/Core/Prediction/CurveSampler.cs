using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace Touchdown
{
    /// <summary>Samples the closed-form curve of the analytic and paper models every Δt: sample n is x(n·Δt).</summary>
    internal readonly struct CurveSampler : IPathSampler
    {
        readonly AnalyticTrajectory m_Curve;
        readonly double m_Step;

        public CurveSampler(in AnalyticTrajectory curve, double step)
        {
            m_Curve = curve;
            m_Step = step;
        }

        public Vector2 Start => m_Curve.PositionAt(0f);

        [MethodImpl(MethodImplOptions.AggressiveInlining)] // once per sample, in the search's innermost loop
        public bool Next(int index, out Vector2 position, out Vector2 velocity)
        {
            position = m_Curve.PositionAt((float)(index * m_Step));
            velocity = default;
            const float limit = PredictionLimits.MaxCoordinate;
            return System.Math.Abs(position.X) <= limit && System.Math.Abs(position.Y) <= limit; // false for NaN and ±∞
        }

        public Vector2 ContactVelocity(float time, Vector2 sampleVelocity) => m_Curve.VelocityAt(time);

        public int Fill(int index, int count, Span<Vector2> positions, Span<Vector2> velocities)
        {
            for (int j = 0; j < count; j++)
            {
                if (!Next(index + j, out positions[j + 1], out velocities[j + 1]))
                    return j;
            }
            return count;
        }

        /// <summary>Unused: curve blocks are inflated by the curve's own bound (<see cref="SearchBlock.OnCurve"/>).</summary>
        public PathBend BlockBend(ReadOnlySpan<Vector2> positions) => default;
    }
}
