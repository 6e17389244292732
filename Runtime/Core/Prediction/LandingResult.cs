using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Where and when a body in flight first touches a surface. A readonly value: predictions never allocate.
    /// Check <see cref="Status"/> first; the geometric fields are meaningful only when it is <see cref="LandingStatus.Landed"/>
    /// or <see cref="LandingStatus.StartedInside"/> (otherwise they are zero), <see cref="CastCount"/> always.
    /// </summary>
    public readonly struct LandingResult
    {
        /// <summary>What happened; see <see cref="LandingStatus"/>.</summary>
        public readonly LandingStatus Status;

        /// <summary>Contact point on the surface (world units).</summary>
        public readonly Vector2 Point;

        /// <summary>
        /// Where the body's centre of mass (the point <see cref="LaunchState.Position"/> describes) is at contact (world units).
        /// The Unity layer's <c>LandingPrediction.BodyPosition</c> is the Rigidbody2D's position derived from it.
        /// </summary>
        public readonly Vector2 CenterOfMass;

        /// <summary>Unit surface normal at the contact, pointing from the surface toward the body.</summary>
        public readonly Vector2 Normal;

        /// <summary>
        /// Seconds from the prediction start to the contact: ((i − 1) + fraction)·step, refined in the analytic model. In
        /// <see cref="MotionModel.FixedStep"/> the instant the engine has the body at <see cref="CenterOfMass"/> when it
        /// registers the contact: where its time-of-impact sweep stops within step i, or (i − 1)·step for a contact found at
        /// the pose a step ended at (<see cref="CollisionDetection"/>).
        /// </summary>
        public readonly float Time;

        /// <summary>
        /// 1-based index i of a step. In <see cref="MotionModel.FixedStep"/> this is the physics step, counted from the prediction,
        /// during which the engine registers the contact (Unity's <c>OnCollisionEnter2D</c>; <c>IsTouching</c> is true after it),
        /// in the mode <see cref="PredictionSettings.CollisionDetection"/>: continuous, the step whose sweep reaches the surface,
        /// or the next one when a step only ended within the contact skin; discrete, the step after the first one that ends
        /// within the skin (Documentation~/how-it-works.md derives both from Box2D's step order).
        /// In the other models it is the sample index of the paper's formula. 0 when nothing was hit.
        /// </summary>
        public readonly int Step;

        /// <summary>Body velocity at the contact (world units per second).</summary>
        public readonly Vector2 ImpactVelocity;

        /// <summary>Angle between <see cref="Normal"/> and up (the direction opposite gravity, +Y when gravity is zero), in degrees [0, 180].</summary>
        public readonly float SurfaceAngle;

        /// <summary>Ground, wall or ceiling, from <see cref="SurfaceAngle"/> and <see cref="PredictionSettings.MaxGroundAngle"/>.</summary>
        public readonly SurfaceKind Surface;

        /// <summary>Casts this prediction issued (its real cost inside Unity). Never above 4 × the steps searched + 64.</summary>
        public readonly int CastCount;

        /// <summary>The caster's opaque id of the surface hit (the Unity layer maps it to the Collider2D); 0 when nothing was hit.</summary>
        public readonly int SurfaceId;

        /// <summary>
        /// Fixed-step model, continuous collision: true when the engine registers the contact in the time-of-impact phase
        /// of <see cref="Step"/> (the body stopped inside the step at <see cref="CenterOfMass"/>), false when the collide
        /// phase registers it at the pose the previous step ended at (see <see cref="EngineContact"/>). False in the other models.
        /// </summary>
        internal readonly bool TimeOfImpact;

        internal LandingResult(
            LandingStatus status, Vector2 point, Vector2 centerOfMass, Vector2 normal, float time, int step,
            Vector2 impactVelocity, float surfaceAngle, SurfaceKind surface, int castCount, int surfaceId,
            bool timeOfImpact = false)
        {
            Status = status;
            Point = point;
            CenterOfMass = centerOfMass;
            Normal = normal;
            Time = time;
            Step = step;
            ImpactVelocity = impactVelocity;
            SurfaceAngle = surfaceAngle;
            Surface = surface;
            CastCount = castCount;
            SurfaceId = surfaceId;
            TimeOfImpact = timeOfImpact;
        }

        /// <summary>A result that carries only a status and the casts spent (no contact).</summary>
        internal static LandingResult Without(LandingStatus status, int castCount) =>
            new LandingResult(status, default, default, default, 0f, 0, default, 0f, SurfaceKind.None, castCount, 0);

        /// <summary>True when <see cref="Status"/> is <see cref="LandingStatus.Landed"/>.</summary>
        public bool HasLanded => Status == LandingStatus.Landed;
    }
}
