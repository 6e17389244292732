using System.Numerics;

namespace Touchdown
{
    // The inverse solve: the launch velocity whose prediction lands on a chosen point (Documentation~/jump-planner.md).
    public static partial class LandingSolver
    {
        /// <summary>How close a planned jump's predicted contact point must come to its target by default (world units).</summary>
        public const float DefaultJumpTolerance = JumpPlanner.DefaultTolerance;

        /// <summary>
        /// Plans the launch velocity that lands the body on <paramref name="target"/>: searches launch velocities meeting
        /// <paramref name="constraint"/>, predicting each with <paramref name="settings"/> exactly as
        /// <see cref="Predict{TCaster}(in LaunchState, in PredictionSettings, ref TCaster)"/> would, so the plan's landing is
        /// a prediction, not an estimate. Allocation-free; never throws.
        /// </summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">Where the body starts, its gravity, gravity scale and damping; its velocity is ignored.</param>
        /// <param name="target">The point on a surface the body should first touch (world units).</param>
        /// <param name="constraint">What is held fixed: nothing (the smallest speed), the speed, the flight time or the apex height.</param>
        /// <param name="settings">The prediction settings, used unchanged for every prediction of the plan.</param>
        /// <param name="caster">Sweeps the body's probe against the world.</param>
        /// <param name="tolerance">How close the predicted contact point must come to the target (world units), in [0.0001, 1].</param>
        /// <returns>The plan; bad input gives a status (see <see cref="JumpPlanStatus"/>), never an exception.</returns>
        public static JumpPlan PlanJump<TCaster>(in LaunchState launch, Vector2 target, in JumpConstraint constraint,
            in PredictionSettings settings, ref TCaster caster, float tolerance = DefaultJumpTolerance)
            where TCaster : ISegmentCaster =>
            JumpPlanner.Plan(launch, target, constraint, settings, ref caster, tolerance);
    }
}
