using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Where the body is at each sample of the search: the physics steps of the fixed-step model
    /// (<see cref="FixedStepSampler{THook}"/>) or the closed-form curve of the analytic and paper models (<see cref="CurveSampler"/>).
    /// The block search (<c>LandingSolver.SearchBlocks</c>) consumes it through a generic constraint, so a sampler is never
    /// boxed and its calls inline.
    /// </summary>
    internal interface IPathSampler
    {
        /// <summary>Sample 0: the launch position (world units).</summary>
        Vector2 Start { get; }

        /// <summary>
        /// Advances to sample <paramref name="index"/> (1, 2, … in order). Returns false when that sample leaves the world
        /// (non-finite, or beyond <see cref="PredictionLimits.MaxCoordinate"/>).
        /// </summary>
        /// <param name="index">The sample's index, one more than the previous call's.</param>
        /// <param name="position">The sample (world units).</param>
        /// <param name="velocity">The velocity the body moved with to reach it, where the sampler has one (else zero).</param>
        bool Next(int index, out Vector2 position, out Vector2 velocity);

        /// <summary>The body's velocity at a contact at <paramref name="time"/> on the segment ending at a sample whose
        /// <see cref="Next"/> velocity was <paramref name="sampleVelocity"/>.</summary>
        Vector2 ContactVelocity(float time, Vector2 sampleVelocity);

        /// <summary>
        /// <see cref="Next"/> for samples <paramref name="index"/> … <paramref name="index"/> + <paramref name="count"/> − 1 into
        /// <paramref name="positions"/> and <paramref name="velocities"/> from element 1 on; returns how many came before the first
        /// that left the world (all <paramref name="count"/> when none did).
        /// </summary>
        int Fill(int index, int count, Span<Vector2> positions, Span<Vector2> velocities);

        /// <summary>
        /// Called once after each block is sampled, with its samples <paramref name="positions"/>[0..n] (sample 0 the previous
        /// block's last): how their second differences x_{k+1} − 2·x_k + x_{k−1} are bounded (<see cref="SearchBlock.Bend"/>).
        /// </summary>
        PathBend BlockBend(ReadOnlySpan<Vector2> positions);
    }
}
