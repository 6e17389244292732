using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace Touchdown
{
    /// <summary>
    /// Samples the fixed-step model: sample n is the pose after n physics steps of <see cref="FixedStepIntegrator"/>, and
    /// the body moves on the straight segment between two samples, as Box2D moves it. Holds the hook by value; the solver
    /// copies it back to the caller's after the search, so a stateful hook sees every step in place (including the steps of the
    /// last block past the contact, see <see cref="IAccelerationHook"/>).
    /// </summary>
    internal struct FixedStepSampler<THook> : IPathSampler where THook : struct, IAccelerationHook
    {
        FixedStepIntegrator m_Body;
        Vector2 m_BlockStartVelocity;

        /// <summary>The hook asked for extra acceleration at the start of every step.</summary>
        public THook Hook;

        public FixedStepSampler(in LaunchState launch, in PredictionSettings settings, in THook hook)
        {
            m_Body = new FixedStepIntegrator(launch, settings);
            m_BlockStartVelocity = launch.Velocity;
            Hook = hook;
        }

        public Vector2 Start => m_Body.Position;

        [MethodImpl(MethodImplOptions.AggressiveInlining)] // once per sample, in the search's innermost loop
        public bool Next(int index, out Vector2 position, out Vector2 velocity)
        {
            m_Body.Step(ref Hook);
            position = m_Body.Position;
            velocity = m_Body.Velocity;
            // |x| ≤ limit is false for NaN and ±∞; x − x is 0 exactly for finite x and NaN otherwise.
            const float limit = PredictionLimits.MaxCoordinate;
            return System.Math.Abs(position.X) <= limit && System.Math.Abs(position.Y) <= limit
                && velocity.X - velocity.X == 0f && velocity.Y - velocity.Y == 0f;
        }

        public Vector2 ContactVelocity(float time, Vector2 sampleVelocity) => sampleVelocity;

        public int Fill(int index, int count, Span<Vector2> positions, Span<Vector2> velocities)
        {
            if (typeof(THook) == typeof(NoExtraAcceleration))
                return m_Body.StepUnhooked(positions, velocities, 1, count, PredictionLimits.MaxCoordinate);
            for (int j = 0; j < count; j++)
            {
                if (!Next(index + j, out positions[j + 1], out velocities[j + 1]))
                    return j;
            }
            return count;
        }

        /// <summary>
        /// The bend of the block just sampled: from the recurrence when its steps were plain (no hook, see
        /// <see cref="FixedStepIntegrator.PlainBend"/>), else measured from the samples (<see cref="BlockSearch.MeasuredBend"/>).
        /// </summary>
        public PathBend BlockBend(ReadOnlySpan<Vector2> positions)
        {
            Vector2 startVelocity = m_BlockStartVelocity;
            bool plain = typeof(THook) == typeof(NoExtraAcceleration) && m_Body.HasPlainRecurrence && !m_Body.Clamped;
            m_BlockStartVelocity = m_Body.Velocity;
            m_Body.Clamped = false;
            return plain ? m_Body.PlainBend(positions[0], startVelocity, m_BlockStartVelocity, positions.Length - 1) : BlockSearch.MeasuredBend(positions);
        }
    }
}
