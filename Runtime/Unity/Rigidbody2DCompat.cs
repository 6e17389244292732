using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// The one place where Unity versions differ for the package: Rigidbody2D's linear velocity and damping were renamed in
    /// Unity 6000.0.11 (<c>velocity</c> → <c>linearVelocity</c>, <c>drag</c> → <c>linearDamping</c>; the old names are obsolete there,
    /// and every earlier version has only the old names). <c>UNITY_6000_0_OR_NEWER</c> cannot tell 6000.0.0–6000.0.10 apart, so the asmdef defines
    /// <c>TOUCHDOWN_LINEAR_VELOCITY</c> through <c>versionDefines</c> for Unity ≥ 6000.0.11. The package's Editor code and tests use
    /// these too (internals are visible to them); the Landing Legs sample has its own (BodyVelocity).
    /// </summary>
    internal static class Rigidbody2DCompat
    {
        /// <summary>The body's linear velocity (world units per second).</summary>
        /// <param name="body">A live Rigidbody2D (not null; Unity throws for a destroyed one).</param>
        /// <returns>Rigidbody2D.linearVelocity (Unity ≥ 6000.0.11) or Rigidbody2D.velocity.</returns>
        public static Vector2 GetLinearVelocity(this Rigidbody2D body)
        {
#if TOUCHDOWN_LINEAR_VELOCITY
            return body.linearVelocity;
#else
            return body.velocity;
#endif
        }

        /// <summary>Sets the body's linear velocity (world units per second).</summary>
        /// <param name="body">A live Rigidbody2D.</param>
        /// <param name="velocity">The new velocity.</param>
        public static void SetLinearVelocity(this Rigidbody2D body, Vector2 velocity)
        {
#if TOUCHDOWN_LINEAR_VELOCITY
            body.linearVelocity = velocity;
#else
            body.velocity = velocity;
#endif
        }

        /// <summary>The body's linear damping (per second, ≥ 0).</summary>
        /// <param name="body">A live Rigidbody2D.</param>
        /// <returns>Rigidbody2D.linearDamping (Unity ≥ 6000.0.11) or Rigidbody2D.drag.</returns>
        public static float GetLinearDamping(this Rigidbody2D body)
        {
#if TOUCHDOWN_LINEAR_VELOCITY
            return body.linearDamping;
#else
            return body.drag;
#endif
        }

        /// <summary>Sets the body's linear damping (per second, ≥ 0).</summary>
        /// <param name="body">A live Rigidbody2D.</param>
        /// <param name="damping">The new damping.</param>
        public static void SetLinearDamping(this Rigidbody2D body, float damping)
        {
#if TOUCHDOWN_LINEAR_VELOCITY
            body.linearDamping = damping;
#else
            body.drag = damping;
#endif
        }

        /// <summary>Approach speed above which contacts bounce (world units per second; Unity's default 1).</summary>
        /// <returns>
        /// Physics2D.bounceThreshold in Unity 6 (every 6000.0 release has it and makes velocityThreshold an error, unlike
        /// linearVelocity, which came with 6000.0.11), Physics2D.velocityThreshold in 2022.3.
        /// </returns>
        internal static float BounceThreshold()
        {
#if UNITY_6000_0_OR_NEWER
            return Physics2D.bounceThreshold;
#else
            return Physics2D.velocityThreshold;
#endif
        }
    }
}
