using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// The landing the legs prepare for: where, when and how hard the body will touch down, and which way is down.
    /// Usually made from a <see cref="LandingResult"/> with <see cref="TryFromResult"/>; tests and custom predictors build it directly.
    /// </summary>
    public readonly struct LandingContact
    {
        /// <summary>Contact point on the surface (world units).</summary>
        public readonly Vector2 Point;

        /// <summary>Surface normal at the contact, pointing away from the surface (unit length expected; <see cref="LandingFootPlacement"/> normalizes it).</summary>
        public readonly Vector2 Normal;

        /// <summary>Seconds until touchdown (≤ 0 once touching).</summary>
        public readonly float TimeToLand;

        /// <summary>Body velocity at touchdown (world units per second).</summary>
        public readonly Vector2 ImpactVelocity;

        /// <summary>Gravity acting on the body (world units per second²); its direction is "down" for the foot probes. Zero means "use the normal".</summary>
        public readonly Vector2 Gravity;

        /// <summary>Creates a contact.</summary>
        /// <param name="point">Contact point on the surface (world units).</param>
        /// <param name="normal">Unit surface normal, away from the surface.</param>
        /// <param name="timeToLand">Seconds until touchdown (≤ 0 once touching).</param>
        /// <param name="impactVelocity">Body velocity at touchdown (world units per second).</param>
        /// <param name="gravity">Gravity on the body (world units per second²).</param>
        public LandingContact(Vector2 point, Vector2 normal, float timeToLand, Vector2 impactVelocity, Vector2 gravity)
        {
            Point = point;
            Normal = normal;
            TimeToLand = timeToLand;
            ImpactVelocity = impactVelocity;
            Gravity = gravity;
        }

        /// <summary>
        /// Takes the contact of a prediction made now: <see cref="LandingResult.Time"/> becomes <see cref="TimeToLand"/>.
        /// </summary>
        /// <param name="result">A prediction from <see cref="LandingSolver"/>.</param>
        /// <param name="gravity">The gravity the prediction used (world units per second²).</param>
        /// <param name="contact">The contact; <c>default</c> when the method returns false.</param>
        /// <returns>True when <paramref name="result"/> is <see cref="LandingStatus.Landed"/> or <see cref="LandingStatus.StartedInside"/>; false for every other status (no contact to prepare for).</returns>
        public static bool TryFromResult(in LandingResult result, Vector2 gravity, out LandingContact contact)
        {
            if (result.Status != LandingStatus.Landed && result.Status != LandingStatus.StartedInside)
            {
                contact = default;
                return false;
            }

            contact = new LandingContact(result.Point, result.Normal, result.Time, result.ImpactVelocity, gravity);
            return true;
        }
    }
}
