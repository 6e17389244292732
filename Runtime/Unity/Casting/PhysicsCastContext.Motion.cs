using UnityEngine;

namespace Touchdown
{
    // Moving platforms: which colliders move and how fast, for the sweeps of MovingPlatformCaster. A static sweep skips them
    // (they are cast in their own frames instead); a mover sweep sees only that mover's colliders.
    internal sealed partial class PhysicsCastContext
    {
        /// <summary>Most movers one prediction follows; later ones are cast where they are.</summary>
        public const int MaxMovers = 8;

        readonly Transform[] m_MoverRoots = new Transform[MaxMovers];
        readonly Rigidbody2D[] m_MoverBodies = new Rigidbody2D[MaxMovers];
        readonly Vector2[] m_MoverVelocities = new Vector2[MaxMovers];
        int m_MoverCount;
        bool m_MotionActive;
        int m_OnlyMover = -1;

        /// <summary>Movers known to this prediction so far.</summary>
        internal int MoverCount => m_MoverCount;

        internal Vector2 MoverVelocity(int index) => m_MoverVelocities[index];

        /// <summary>Takes the enabled <see cref="PlatformMotion"/>s as movers and turns motion handling on until the next Begin.</summary>
        internal void BeginMotion()
        {
            m_MotionActive = true;
            m_MoverCount = 0;
            m_OnlyMover = -1;
            var active = PlatformMotion.Active;
            for (int i = 0; i < active.Count && m_MoverCount < MaxMovers; i++)
            {
                PlatformMotion platform = active[i];
                if (platform == null || platform.transform == m_IgnoredHierarchy)
                    continue;
                m_MoverRoots[m_MoverCount] = platform.transform;
                m_MoverBodies[m_MoverCount] = null;
                m_MoverVelocities[m_MoverCount] = platform.EffectiveVelocity;
                m_MoverCount++;
            }
        }

        /// <summary>−1: a static sweep (movers skipped); otherwise a sweep that sees only mover <paramref name="index"/>.</summary>
        internal void SweepOnly(int index) => m_OnlyMover = index;

        void ResetMotion()
        {
            m_MotionActive = false;
            m_MoverCount = 0;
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
