using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// The demo's character controller: run with A/D or the arrows, jump with Space/W/Up, toggle the auto-jump with J. The
    /// auto-jump hops along the level on its own (ballistic hops of varied height and length, turning round at the ends), so the
    /// sample shows the legs with no input at all. Jumps set the Rigidbody2D's velocity; in flight the body is left to physics.
    /// </summary>
    /// <remarks>
    /// Runs before the <see cref="LandingPredictor"/> (execution order −20), so a jump made in FixedUpdate is predicted in the
    /// same physics step. Ground is any contact whose normal is within 50° of up. Nothing is allocated per frame.
    /// </remarks>
    [AddComponentMenu("Touchdown/Samples/Landing Legs Character")]
    [DisallowMultipleComponent]
    [DefaultExecutionOrder(-20)]
    public sealed class LandingLegsCharacter : MonoBehaviour
    {
        const float k_MinGroundNormalY = 0.64f; // cos 50°
        const int k_MaxContacts = 8;

        static readonly Vector2[] s_AutoHops = // (horizontal speed, jump speed), world units per second, cycled through
        {
            new Vector2(2.6f, 6.4f), new Vector2(3.6f, 7.6f), new Vector2(1.8f, 5.6f), new Vector2(4.2f, 6.8f), new Vector2(3f, 8.2f),
        };

        [SerializeField, Tooltip("Ground speed with A/D or the arrow keys (world units per second).")]
        [Min(0f)]
        float m_RunSpeed = 3.5f;

        [SerializeField, Tooltip("Upward speed of a jump (world units per second).")]
        [Min(0f)]
        float m_JumpSpeed = 7.5f;

        [SerializeField, Tooltip("How fast the keys change the horizontal speed in the air (world units per second²). 0: no air control.")]
        [Min(0f)]
        float m_AirAcceleration = 12f;

        [SerializeField, Tooltip("Hop along the level on its own. J toggles it while playing.")]
        bool m_AutoJump = true;

        [SerializeField, Tooltip("Seconds on the ground between automatic hops (the crouch plays meanwhile).")]
        [Min(0f)]
        float m_AutoJumpDelay = 0.55f;

        [SerializeField, Tooltip("The auto-jump turns round beyond these world X coordinates (min, max).")]
        Vector2 m_AutoJumpRange = new Vector2(-8f, 8f);

        readonly ContactPoint2D[] m_Contacts = new ContactPoint2D[k_MaxContacts];
        Rigidbody2D m_Body;
        Collider2D m_Collider;
        float m_Move;
        bool m_JumpQueued;
        bool m_Grounded;
        float m_GroundedTime;
        float m_AutoDirection = 1f;
        int m_AutoHop;

        /// <summary>True while the auto-jump drives the character.</summary>
        public bool AutoJump { get => m_AutoJump; set => m_AutoJump = value; }

        /// <summary>The world X range the auto-jump hops within (x = min, y = max).</summary>
        public Vector2 AutoJumpRange { get => m_AutoJumpRange; set => m_AutoJumpRange = value; }

        /// <summary>True when the body touched ground in the last physics step.</summary>
        public bool IsGrounded => m_Grounded;

        void Awake()
        {
            TryGetComponent(out m_Body);
            TryGetComponent(out m_Collider);
        }

        void Update()
        {
            if (DemoKeyboard.AutoJumpTogglePressed())
                m_AutoJump = !m_AutoJump;
            if (DemoKeyboard.JumpPressed())
                m_JumpQueued = true;
            m_Move = DemoKeyboard.Horizontal();
            if (m_Move != 0f)
                m_AutoJump = false; // a key press takes over from the auto-pilot
        }

        void FixedUpdate()
        {
            if (m_Body == null || m_Collider == null)
                return;
            m_Grounded = TouchesGround();
            m_GroundedTime = m_Grounded ? m_GroundedTime + Time.fixedDeltaTime : 0f;
            Vector2 velocity = BodyVelocity.Get(m_Body);
            if (m_Grounded)
                velocity.x = m_Move * m_RunSpeed;
            else if (m_Move != 0f)
                velocity.x = MoveTowards(velocity.x, m_Move * m_RunSpeed, m_AirAcceleration * Time.fixedDeltaTime);

            if (m_Grounded && m_JumpQueued)
                velocity.y = m_JumpSpeed;
            else if (m_Grounded && m_AutoJump && m_GroundedTime >= m_AutoJumpDelay)
                velocity = AutoHop();
            m_JumpQueued = false;
            BodyVelocity.Set(m_Body, velocity);
        }

        Vector2 AutoHop()
        {
            float x = m_Body.position.x;
            if (x > m_AutoJumpRange.y)
                m_AutoDirection = -1f;
            else if (x < m_AutoJumpRange.x)
                m_AutoDirection = 1f;
            Vector2 hop = s_AutoHops[m_AutoHop];
            m_AutoHop = (m_AutoHop + 1) % s_AutoHops.Length;
            m_GroundedTime = 0f;
            return new Vector2(hop.x * m_AutoDirection, hop.y);
        }

        bool TouchesGround()
        {
            int count = m_Collider.GetContacts(m_Contacts);
            for (int i = 0; i < count; i++)
            {
                if (m_Contacts[i].normal.y >= k_MinGroundNormalY)
                    return true;
            }
            return false;
        }

        static float MoveTowards(float current, float target, float maxDelta) =>
            current < target ? System.Math.Min(current + maxDelta, target) : System.Math.Max(current - maxDelta, target);
    }
}
