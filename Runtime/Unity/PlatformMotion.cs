using System.Collections.Generic;
using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// Declares that the colliders on this GameObject and its children move, so landing predictions cast them where they will be
    /// (in their own frame, exact for a constant velocity) instead of where they are. Add it to platforms moved by script,
    /// Transform or <c>MovePosition</c>, whose Rigidbody2D reports no velocity; a Kinematic Rigidbody2D moving by its own velocity
    /// needs none when a prediction's sweep meets it where it is now, but the component makes every prediction know it (an
    /// elevator rising from below the path). Rotation is not followed: predictions treat the platform as translating.
    /// </summary>
    [AddComponentMenu("Touchdown/Platform Motion")]
    [DisallowMultipleComponent]
    [HelpURL(DocumentationLinks.Root + "how-it-works.md")]
    public sealed class PlatformMotion : MonoBehaviour
    {
        static readonly List<PlatformMotion> s_Active = new List<PlatformMotion>();

        [SerializeField, Tooltip("Velocity of the platform while it is moved by script (world units per second). Used when its Rigidbody2D reports no velocity. A NaN or infinite component makes it zero.")]
        Vector2 m_Velocity;

        Rigidbody2D m_Body;

        /// <summary>
        /// The declared velocity (world units per second); set it each time your script changes the platform's motion. A value with
        /// a NaN or infinite component is stored as zero (a still platform), so landing and bounce predictions agree on it.
        /// </summary>
        public Vector2 Velocity
        {
            get => m_Velocity;
            set => m_Velocity = Finite(value);
        }

        /// <summary>
        /// The velocity predictions use: the Rigidbody2D's own when it has a finite, non-zero one, else <see cref="Velocity"/>.
        /// Always finite; zero means the platform is treated as still (cast where it is).
        /// </summary>
        public Vector2 EffectiveVelocity
        {
            get
            {
                if (m_Body != null && m_Body.bodyType != RigidbodyType2D.Static)
                {
                    Vector2 own = Finite(m_Body.GetLinearVelocity());
                    if (own != Vector2.zero)
                        return own;
                }
                return Finite(m_Velocity); // a serialized value set around OnValidate (a script in the Editor) is checked here too
            }
        }

        /// <summary>Enabled platforms, in the order they were enabled.</summary>
        internal static List<PlatformMotion> Active => s_Active;

        void OnEnable()
        {
            TryGetComponent(out m_Body);
            s_Active.Add(this);
        }

        void OnDisable() => s_Active.Remove(this);

        void OnValidate() => m_Velocity = Finite(m_Velocity);

        // A velocity with a NaN or infinite component becomes zero: a platform that cannot be followed is cast where it is.
        static Vector2 Finite(Vector2 velocity) =>
            float.IsNaN(velocity.x) || float.IsInfinity(velocity.x) || float.IsNaN(velocity.y) || float.IsInfinity(velocity.y) ? Vector2.zero : velocity;
    }
}
