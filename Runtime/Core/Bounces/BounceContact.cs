using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// One contact of a sequence: the touch as a landing prediction reports it, how the engine resolves it and the
    /// velocity the body leaves with. Times and steps count from the start of the whole sequence.
    /// </summary>
    public readonly struct BounceContact
    {
        /// <summary>
        /// The touch: point, body position, normal, time, step, impact velocity, surface angle, kind and id, exactly as
        /// <see cref="LandingSolver"/> reports a first contact, with <see cref="LandingResult.Time"/> and
        /// <see cref="LandingResult.Step"/> counted from the start of the sequence and <see cref="LandingResult.CastCount"/>
        /// the casts spent on this flight.
        /// </summary>
        public readonly LandingResult Contact;

        /// <summary>Body velocity after the contact (world units per second): what the body leaves the surface with.</summary>
        public readonly Vector2 VelocityAfter;

        /// <summary>
        /// The 1-based physics step, from the start of the sequence, in which the engine applies the contact impulse. In the
        /// fixed-step model that is the step in which it registers the contact, <see cref="LandingResult.Step"/> of
        /// <see cref="Contact"/> (in its time-of-impact phase or its collide phase, see <see cref="TimeOfImpact"/>); in the
        /// other models the step containing the touch time.
        /// </summary>
        public readonly int ResolvedStep;

        /// <summary>Where the body is when the engine resolves the contact (world units): the time-of-impact pose after its push-out, or the pose the collide phase registered (the contact's body position).</summary>
        public readonly Vector2 ResolvedPosition;

        /// <summary>Body position at the end of <see cref="ResolvedStep"/> (world units): where the next flight starts.</summary>
        public readonly Vector2 PositionAfter;

        /// <summary>Mixed friction coefficient of this contact.</summary>
        public readonly float Friction;

        /// <summary>Mixed restitution of this contact.</summary>
        public readonly float Restitution;

        /// <summary>True when restitution applied (the approach speed exceeded the bounce threshold and the restitution is positive).</summary>
        public readonly bool Bounced;

        /// <summary>True when the engine's time-of-impact phase registers and resolves the contact inside its step (Box2D's <c>SolveTOI</c>); false when the collide phase does, at the pose the previous step ended at.</summary>
        public readonly bool TimeOfImpact;

        /// <summary>Index of the touch's body position in the path buffer of the overload that writes one; −1 without a path or when the buffer filled before it.</summary>
        public readonly int PathIndex;

        internal BounceContact(in LandingResult contact, Vector2 velocityAfter, int resolvedStep, Vector2 resolvedPosition,
            Vector2 positionAfter, float friction, float restitution, bool bounced, bool timeOfImpact)
        {
            Contact = contact;
            VelocityAfter = velocityAfter;
            ResolvedStep = resolvedStep;
            ResolvedPosition = resolvedPosition;
            PositionAfter = positionAfter;
            Friction = friction;
            Restitution = restitution;
            Bounced = bounced;
            TimeOfImpact = timeOfImpact;
            PathIndex = -1;
        }

        BounceContact(in BounceContact other, int pathIndex)
        {
            this = other;
            PathIndex = pathIndex;
        }

        /// <summary>A copy that points at <paramref name="pathIndex"/> in the path buffer.</summary>
        internal BounceContact WithPathIndex(int pathIndex) => new BounceContact(this, pathIndex);
    }
}
