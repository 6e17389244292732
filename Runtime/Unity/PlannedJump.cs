using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// A jump planned by <see cref="LandingPredictor.TryPlanJump(Vector2, JumpConstraint, out PlannedJump)"/>: the core's
    /// <see cref="JumpPlan"/> in Unity types, plus the prediction of the planned velocity with the Collider2D it touches.
    /// A readonly value; making one never allocates. Check <see cref="Status"/> first.
    /// </summary>
    public readonly struct PlannedJump
    {
        /// <summary>The core's plan (velocity in the core's vector type, casts and iterations of the search).</summary>
        public readonly JumpPlan Plan;

        /// <summary>
        /// The prediction of <see cref="Velocity"/> from the same launch, made once more after planning so that its
        /// <see cref="LandingPrediction.Collider"/> is known: the target's surface when found, what blocks the arc when blocked.
        /// <c>default</c> (status None) when no arc was planned.
        /// </summary>
        public readonly LandingPrediction Landing;

        internal PlannedJump(in JumpPlan plan, in LandingPrediction landing)
        {
            Plan = plan;
            Landing = landing;
        }

        /// <summary>What happened; see <see cref="JumpPlanStatus"/>.</summary>
        public JumpPlanStatus Status => Plan.Status;

        /// <summary>True when <see cref="Status"/> is <see cref="JumpPlanStatus.Found"/>.</summary>
        public bool IsFound => Plan.IsFound;

        /// <summary>The launch velocity to give the Rigidbody2D (world units per second); see <see cref="JumpPlan.Velocity"/> for the other statuses.</summary>
        public Vector2 Velocity => Plan.Velocity.ToUnity();

        /// <summary>True when the plan is the high arc of a fixed-speed jump.</summary>
        public bool IsHighArc => Plan.IsHighArc;

        /// <summary>Distance from the predicted contact point to the target (world units); +∞ when nothing was touched.</summary>
        public float Miss => Plan.Miss;

        /// <summary>Seconds from launch to the touch on the target (or on what blocks the arc).</summary>
        public float FlightTime => Landing.Time;

        /// <summary>The surface the arc touches first: the target's when found, the blocker's when blocked; null otherwise.</summary>
        public Collider2D Collider => Landing.Collider;

        /// <summary>Physics queries the plan cost: its predictions plus the final one that found <see cref="Collider"/>.</summary>
        public int CastCount => Plan.Casts + Landing.CastCount;

        /// <summary>Runs of the motion model during the search (no physics queries); see <see cref="JumpPlan.Iterations"/>.</summary>
        public int Iterations => Plan.Iterations;

        /// <summary>
        /// Launches <paramref name="body"/> on the plan: sets its linear velocity to <see cref="Velocity"/> (<c>linearVelocity</c>
        /// from Unity 6000.0.11, <c>velocity</c> before) when the plan <see cref="IsFound"/>; otherwise, or with a null body,
        /// does nothing. Never throws for a destroyed body.
        /// </summary>
        /// <param name="body">The Rigidbody2D the plan was made for.</param>
        /// <returns>True when the velocity was set.</returns>
        public bool ApplyTo(Rigidbody2D body)
        {
            if (!IsFound || body == null)
                return false;
            body.SetLinearVelocity(Velocity);
            return true;
        }
    }
}
