using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// A <see cref="LandingResult"/> from the core plus what only Unity knows: the Collider2D that was hit and the offset between
    /// the Rigidbody2D's position and its centre of mass. A readonly value; making one never allocates.
    /// Check <see cref="Status"/> first: the geometric values are meaningful only when it is <see cref="LandingStatus.Landed"/>
    /// or <see cref="LandingStatus.StartedInside"/> (otherwise they are zero).
    /// </summary>
    public readonly struct LandingPrediction
    {
        /// <summary>The core's result, in the core's vector type, for the body's centre of mass.</summary>
        public readonly LandingResult Result;

        /// <summary>The collider that will be touched; null when nothing was hit or the collider was destroyed since.</summary>
        public readonly Collider2D Collider;

        /// <summary>
        /// True when the path written with this prediction was cut short because its buffer filled before the path ended (it then
        /// holds the path's first points): the <c>arc</c> buffer of an explicit-launch prediction, or
        /// <see cref="LandingPredictor.LastPath"/> (at most <see cref="LandingPredictor.MaxPathPoints"/> points) for a body
        /// prediction. False when the whole path fit or no path was asked for.
        /// </summary>
        public readonly bool PathTruncated;

        readonly Vector2 m_CenterOfMassOffset;
        readonly int m_PlatformCasts;

        // platformCasts: the moving-platform sweeps the Unity layer added to the core's casts (PhysicsCastContext.MoverCasts).
        internal LandingPrediction(in LandingResult result, Collider2D collider, Vector2 centerOfMassOffset, bool pathTruncated = false,
            int platformCasts = 0)
        {
            Result = result;
            Collider = collider;
            m_CenterOfMassOffset = centerOfMassOffset;
            PathTruncated = pathTruncated;
            m_PlatformCasts = platformCasts;
        }

        /// <summary>What happened; see <see cref="LandingStatus"/> and the status table in <c>Documentation~/landing-predictor.md</c>.</summary>
        public LandingStatus Status => Result.Status;

        /// <summary>True when <see cref="Status"/> is <see cref="LandingStatus.Landed"/>.</summary>
        public bool HasLanded => Result.HasLanded;

        /// <summary>Contact point on the surface (world units).</summary>
        public Vector2 Point => Result.Point.ToUnity();

        /// <summary>Unit surface normal at the contact, pointing from the surface toward the body.</summary>
        public Vector2 Normal => Result.Normal.ToUnity();

        /// <summary>Where <c>Rigidbody2D.position</c> (the body's origin; the transform's position without a body) will be at contact (world units).</summary>
        public Vector2 BodyPosition => Result.CenterOfMass.ToUnity() - m_CenterOfMassOffset;

        /// <summary>Where the body's centre of mass will be at contact (world units): the point the core predicted.</summary>
        public Vector2 CenterOfMass => Result.CenterOfMass.ToUnity();

        /// <summary>Seconds from the state the prediction read to the contact (see <see cref="LandingPredictor.TimeToLand"/> for "from now").</summary>
        public float Time => Result.Time;

        /// <summary>
        /// In the fixed-step model, the physics step i (1-based, counted from the predicted state) during which Unity registers the
        /// contact: <c>OnCollisionEnter2D</c> comes for step i and <c>IsTouching</c> is true after it, in the body's
        /// <c>collisionDetectionMode</c> (Documentation~/how-it-works.md). In the other models the sample index of the paper's
        /// formula. 0 when nothing was hit.
        /// </summary>
        public int Step => Result.Step;

        /// <summary>Body velocity at the contact (world units per second).</summary>
        public Vector2 ImpactVelocity => Result.ImpactVelocity.ToUnity();

        /// <summary>Angle between <see cref="Normal"/> and up (opposite gravity), in degrees [0, 180].</summary>
        public float SurfaceAngle => Result.SurfaceAngle;

        /// <summary>Ground, wall or ceiling (see <see cref="LandingPredictor.MaxGroundAngle"/>); <see cref="SurfaceKind.None"/> when nothing was hit.</summary>
        public SurfaceKind Surface => Result.Surface;

        /// <summary>
        /// The sweeps this prediction cost: those the core asked for (<see cref="LandingResult.CastCount"/>) plus one per moving
        /// platform (<see cref="PlatformMotion"/>, or a Kinematic Rigidbody2D moving by its velocity) swept in its own frame for
        /// each of them. Each is one Unity cast query (a ray or shape cast), except with <see cref="CastShape.AttachedColliders"/>,
        /// where each is one per collider. A sweep that starts touching a surface also asks <c>Collider2D.ClosestPoint</c>, which
        /// is not counted here.
        /// </summary>
        public int CastCount => Result.CastCount + m_PlatformCasts;
    }
}
