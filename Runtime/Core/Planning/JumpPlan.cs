using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The result of <see cref="LandingSolver.PlanJump{TCaster}(in LaunchState, Vector2, in JumpConstraint, in PredictionSettings, ref TCaster, float)"/>:
    /// a launch velocity and the prediction it gives. A readonly value: planning never allocates. Check <see cref="Status"/> first.
    /// </summary>
    public readonly struct JumpPlan
    {
        /// <summary>What happened; see <see cref="JumpPlanStatus"/>.</summary>
        public readonly JumpPlanStatus Status;

        /// <summary>
        /// The launch velocity (world units per second): the plan when <see cref="Status"/> is <see cref="JumpPlanStatus.Found"/>,
        /// the blocked arc's when <see cref="JumpPlanStatus.Blocked"/>, the last arc tried (or zero) otherwise.
        /// </summary>
        public readonly Vector2 Velocity;

        /// <summary>
        /// The prediction for <see cref="Velocity"/>, made with the same caster and settings: where and when it touches
        /// (on the target when found; on what blocks it when blocked). <c>default</c> when no arc was predicted.
        /// </summary>
        public readonly LandingResult Landing;

        /// <summary>True when <see cref="Velocity"/> is the high arc of a fixed-speed plan (the later root); false otherwise.</summary>
        public readonly bool IsHighArc;

        /// <summary>Distance from the predicted contact point to the target (world units); +∞ when nothing was touched or no arc was predicted.</summary>
        public readonly float Miss;

        /// <summary>Casts issued by every prediction of the plan (the cost inside a physics engine).</summary>
        public readonly int Casts;

        /// <summary>Runs of the motion model made by the root finding (each integrates the path once, casting nothing); at most 20 000.</summary>
        public readonly int Iterations;

        internal JumpPlan(JumpPlanStatus status, Vector2 velocity, in LandingResult landing, bool isHighArc, float miss, int casts, int iterations)
        {
            Status = status;
            Velocity = velocity;
            Landing = landing;
            IsHighArc = isHighArc;
            Miss = miss;
            Casts = casts;
            Iterations = iterations;
        }

        /// <summary>True when <see cref="Status"/> is <see cref="JumpPlanStatus.Found"/>.</summary>
        public bool IsFound => Status == JumpPlanStatus.Found;

        internal static JumpPlan Without(JumpPlanStatus status) =>
            new JumpPlan(status, Vector2.Zero, default, false, float.PositiveInfinity, 0, 0);

        internal JumpPlan WithCost(int casts, int iterations) =>
            new JumpPlan(Status, Velocity, Landing, IsHighArc, Miss, casts, iterations);
    }
}
