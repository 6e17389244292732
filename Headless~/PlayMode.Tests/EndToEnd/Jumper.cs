using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// A minimal platformer controller for the twin level: after <see cref="RestSteps"/> fixed steps on the ground (a contact
    /// whose normal points up) it jumps with <see cref="Launch"/>, turning round beyond ±<see cref="TurnX"/>. Order −20, before
    /// the LandingPredictor (100), so each jump is predicted in the step it is made.
    /// </summary>
    [DefaultExecutionOrder(-20)]
    public sealed class Jumper : MonoBehaviour
    {
        /// <summary>Jump velocity (x is flipped when turning round), world units per second.</summary>
        public Vector2 Launch = new Vector2(3f, 7f);
        /// <summary>Fixed steps to stand before the next jump.</summary>
        public int RestSteps = 10;
        /// <summary>Turn round beyond this |x|.</summary>
        public float TurnX = 6f;
        /// <summary>Jumps made.</summary>
        public int Jumps;

        readonly ContactPoint2D[] m_Contacts = new ContactPoint2D[8];
        Rigidbody2D m_Body;
        Collider2D m_Collider;
        int m_Grounded;
        float m_Direction = 1f;

        void Awake()
        {
            TryGetComponent(out m_Body);
            TryGetComponent(out m_Collider);
        }

        void FixedUpdate()
        {
            bool grounded = false;
            int n = m_Collider.GetContacts(m_Contacts);
            for (int i = 0; i < n; i++)
                grounded |= m_Contacts[i].normal.y > 0.7f;
            m_Grounded = grounded ? m_Grounded + 1 : 0;
            if (m_Grounded < RestSteps)
                return;
            if (m_Body.position.x > TurnX)
                m_Direction = -1f;
            else if (m_Body.position.x < -TurnX)
                m_Direction = 1f;
            m_Body.SetLinearVelocity(new Vector2(Launch.x * m_Direction, Launch.y));
            m_Grounded = 0;
            Jumps++;
        }
    }
}
