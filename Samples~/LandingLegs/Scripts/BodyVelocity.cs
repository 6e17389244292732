using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// The sample's one Unity-version shim: Unity 6000.0.11 renamed <c>Rigidbody2D.velocity</c> to <c>linearVelocity</c> and marks
    /// the old name obsolete. The asmdef's versionDefines set TOUCHDOWN_LINEAR_VELOCITY from that version on.
    /// </summary>
    static class BodyVelocity
    {
        /// <summary>The body's linear velocity (world units per second).</summary>
        public static Vector2 Get(Rigidbody2D body)
        {
#if TOUCHDOWN_LINEAR_VELOCITY
            return body.linearVelocity;
#else
            return body.velocity;
#endif
        }

        /// <summary>Sets the body's linear velocity (world units per second).</summary>
        public static void Set(Rigidbody2D body, Vector2 velocity)
        {
#if TOUCHDOWN_LINEAR_VELOCITY
            body.linearVelocity = velocity;
#else
            body.velocity = velocity;
#endif
        }
    }
}
