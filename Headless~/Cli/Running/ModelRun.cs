using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>One scenario predicted with one model: the core's result and the path it walked.</summary>
    internal sealed class ModelRun
    {
        public MotionModel Model;
        public PredictionSettings Settings;
        public LandingResult Result;

        /// <summary>The path the core wrote: launch position, each step's position, then the landing body position.</summary>
        public Vector2[] Path;

        public int PathCount;
        public bool PathTruncated;

        /// <summary>The contact sequence when the scenario asks for bounces; null otherwise.</summary>
        public BounceRun Bounces;

        /// <summary>The jump plan when the run was planned (<c>plan</c>, or <c>draw</c> of a scenario with a target); null otherwise.</summary>
        public JumpPlan? Plan;

        /// <summary>A blocked plan's arc past what blocks it, as it would fly through (for drawing); null otherwise.</summary>
        public Vector2[] BlockedPath;

        /// <summary>The step this run used (seconds): the model's active step.</summary>
        public float Step => Settings.ActiveStep;

        /// <summary>True when the result carries a contact (landed, or touching at the start).</summary>
        public bool Hit => Result.Status == LandingStatus.Landed || Result.Status == LandingStatus.StartedInside;
    }
}
