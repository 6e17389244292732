using UnityEngine;

namespace Touchdown
{
    // Moving platforms: which colliders move and how fast, for the sweeps of MovingPlatformCaster. A static sweep skips them
    // (they are cast in their own frames instead); a mover sweep sees only that mover's colliders.
    internal sealed partial class PhysicsCastContext
    {
        /// <summary>Most movers one prediction follows (the nearest to the body); farther ones are cast where they are.</summary>
        public const int MaxMovers = 8;

        readonly Transform[] m_MoverRoots = new Transform[MaxMovers];
        readonly Rigidbody2D[] m_MoverBodies = new Rigidbody2D[MaxMovers];
        readonly Vector2[] m_MoverVelocities = new Vector2[MaxMovers];
        readonly float[] m_MoverDistances = new float[MaxMovers];
        int m_MoverCount;
        int m_MoverCasts;
        bool m_MotionActive;
        int m_OnlyMover = -1;

        /// <summary>Movers known to this prediction so far.</summary>
        internal int MoverCount => m_MoverCount;

        /// <summary>
        /// Mover sweeps since <see cref="BeginMotion"/>: casts the core never sees (it counts one per sweep it asks for), each
        /// costing the physics queries of one such sweep. <see cref="LandingPrediction.CastCount"/> adds them.
        /// </summary>
        internal int MoverCasts => m_MoverCasts;

        internal Vector2 MoverVelocity(int index) => m_MoverVelocities[index];

        /// <summary>Counts one mover sweep (see <see cref="MoverCasts"/>).</summary>
        internal void CountMoverCast() => m_MoverCasts++;

        /// <summary>The Unity-side prediction of a core result just solved through this context: its collider and the mover sweeps it cost.</summary>
        /// <param name="result">The core's result.</param>
        /// <param name="centerOfMassOffset">Centre of mass minus <c>Rigidbody2D.position</c>.</param>
        /// <param name="pathTruncated">Whether the path buffer filled before the path ended.</param>
        /// <returns>The prediction.</returns>
        internal LandingPrediction Predicted(in LandingResult result, Vector2 centerOfMassOffset, bool pathTruncated) =>
            new LandingPrediction(result, FindCollider(result.SurfaceId), centerOfMassOffset, pathTruncated, m_MoverCasts);

        /// <summary>
        /// Takes the enabled <see cref="PlatformMotion"/>s that can move into the path as movers and turns motion handling on until
        /// the next Begin. Skipped: still platforms (zero effective velocity; the static sweep meets them where they are) and those
        /// outside this prediction's physics scene (its queries never meet them). Of the rest, the <see cref="MaxMovers"/> nearest
        /// to the predicted body are kept, so a crowded scene cannot push out the platform under it. Allocation-free.
        /// </summary>
        internal void BeginMotion()
        {
            m_MotionActive = true;
            m_MoverCount = 0;
            m_MoverCasts = 0;
            m_OnlyMover = -1;
            Vector2 body = m_HasIgnoredHierarchy ? (Vector2)m_IgnoredHierarchy.position : Vector2.zero;
            var active = PlatformMotion.Active;
            for (int i = 0; i < active.Count; i++)
            {
                PlatformMotion platform = active[i];
                if (platform == null || platform.transform == m_IgnoredHierarchy)
                    continue;
                Vector2 velocity = platform.EffectiveVelocity;
                float speedSquared = velocity.sqrMagnitude;
                if (!(speedSquared > 0f) || float.IsInfinity(speedSquared) || !InThisScene(platform.gameObject))
                    continue;
                KeepNearest(platform.transform, velocity, ((Vector2)platform.transform.position - body).sqrMagnitude);
            }
        }

        // Adds a mover, or replaces the farthest one kept when it is nearer.
        void KeepNearest(Transform root, Vector2 velocity, float distanceSquared)
        {
            int slot = m_MoverCount;
            if (slot == MaxMovers)
            {
                slot = 0;
                for (int i = 1; i < MaxMovers; i++)
                {
                    if (m_MoverDistances[i] > m_MoverDistances[slot])
                        slot = i;
                }
                if (!(distanceSquared < m_MoverDistances[slot]))
                    return;
            }
            else
                m_MoverCount++;
            m_MoverRoots[slot] = root;
            m_MoverBodies[slot] = null;
            m_MoverVelocities[slot] = velocity;
            m_MoverDistances[slot] = distanceSquared;
        }

        // Whether a GameObject's colliders live in the physics scene this prediction queries. GetPhysicsScene2D throws for an invalid
        // scene or a destroyed physics scene; those fall back to the default physics scene, as the predictor's own scene does.
        bool InThisScene(GameObject owner)
        {
            PhysicsScene2D scene;
            try
            {
                scene = owner.scene.IsValid() ? owner.scene.GetPhysicsScene2D() : Physics2D.defaultPhysicsScene;
            }
            catch (System.Exception)
            {
                scene = Physics2D.defaultPhysicsScene;
            }
            return scene == m_Scene;
        }

        /// <summary>−1: a static sweep (movers skipped); otherwise a sweep that sees only mover <paramref name="index"/>.</summary>
        internal void SweepOnly(int index) => m_OnlyMover = index;

        void ResetMotion()
        {
            m_MotionActive = false;
            m_MoverCount = 0;
            m_MoverCasts = 0;
            m_OnlyMover = -1;
        }

        /// <summary>The mover <paramref name="collider"/> belongs to, or −1. A collider of a Kinematic Rigidbody2D moving by its velocity becomes a mover when first met.</summary>
        internal int MoverOf(Collider2D collider)
        {
            if (collider == null)
                return -1;
            Rigidbody2D body = collider.attachedRigidbody;
            for (int i = 0; i < m_MoverCount; i++)
            {
                if (m_MoverBodies[i] != null ? body == m_MoverBodies[i] : collider.transform.IsChildOf(m_MoverRoots[i]))
                    return i;
            }
            if (body != null && body.bodyType == RigidbodyType2D.Kinematic && m_MoverCount < MaxMovers)
            {
                Vector2 velocity = body.GetLinearVelocity();
                if (velocity != Vector2.zero)
                {
                    m_MoverRoots[m_MoverCount] = body.transform;
                    m_MoverBodies[m_MoverCount] = body;
                    m_MoverVelocities[m_MoverCount] = velocity;
                    return m_MoverCount++;
                }
            }
            return -1;
        }

        // Static sweeps skip movers; a mover sweep skips everything else.
        bool RejectedByMotion(Collider2D collider)
        {
            if (!m_MotionActive)
                return false;
            int mover = MoverOf(collider);
            return m_OnlyMover < 0 ? mover >= 0 : mover != m_OnlyMover;
        }
    }
}
