using System.Numerics;

namespace Touchdown
{
    /// <summary>The mixed coefficients, threshold and surface velocity of one contact.</summary>
    internal readonly struct ContactRules
    {
        public readonly float Friction;
        public readonly float Restitution;
        public readonly float Threshold;
        public readonly Vector2 SurfaceVelocity;

        public ContactRules(float friction, float restitution, float threshold, Vector2 surfaceVelocity)
        {
            Friction = friction;
            Restitution = restitution;
            Threshold = threshold;
            SurfaceVelocity = surfaceVelocity;
        }

        /// <summary>The contact solve on the velocity relative to the surface (which has infinite mass), in the world frame.</summary>
        public Vector2 Resolve(Vector2 velocity, Vector2 normal, out bool bounced) =>
            ContactResponse.Resolve(velocity - SurfaceVelocity, normal, Friction, Restitution, Threshold, out bounced) + SurfaceVelocity;
    }
}
