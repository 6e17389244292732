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
        /// Fixed-step model: the 1-based physics step in which the engine applies the contact impulse; the same step as
        /// <see cref="LandingResult.Step"/> when the time-of-impact phase catches the touch, the next one otherwise
        /// (see <see cref="TimeOfImpact"/>). Other models: <see cref="LandingResult.Step"/>.
        /// </summary>
        public readonly int ResolvedStep;

        /// <summary>Where the body is when the engine resolves the contact (world units): the time-of-impact pose after its push-out, or the end of the touching step.</summary>
        public readonly Vector2 ResolvedPosition;

        /// <summary>Body position at the end of <see cref="ResolvedStep"/> (world units): where the next flight starts.</summary>
        public readonly Vector2 PositionAfter;

        /// <summary>Mixed friction coefficient of this contact.</summary>
        public readonly float Friction;

        /// <summary>Mixed restitution of this contact.</summary>
        public readonly float Restitution;

        /// <summary>True when restitution applied (the approach speed exceeded the bounce threshold and the restitution is positive).</summary>
        public readonly bool Bounced;

        /// <summary>True when the engine's continuous phase resolves the contact inside the touching step (Box2D's <c>SolveTOI</c>).</summary>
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
