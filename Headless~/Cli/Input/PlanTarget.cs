using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>A validated <c>target</c>: the point <c>plan</c> lands on and the core constraint it holds.</summary>
    internal sealed class PlanTarget
    {
        /// <summary>The point on a surface the body should first touch (world units).</summary>
        public Vector2 Point;

        /// <summary>What is held fixed (nothing: the smallest launch speed).</summary>
        public JumpConstraint Constraint;
    }
}
