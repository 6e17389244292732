using System.Numerics;

namespace Touchdown
{
    /// <summary>What a caster found along a <see cref="SweepQuery"/>.</summary>
    public readonly struct CastHit
    {
        /// <summary>Contact point on the surface (world units).</summary>
        public readonly Vector2 Point;

        /// <summary>Unit surface normal at the contact, pointing from the surface toward the probe.</summary>
        public readonly Vector2 Normal;

        /// <summary>
        /// Where the path point (the body's centre of mass, the point the <see cref="SweepQuery"/> moves) is at the moment of
        /// contact (world units); for an uninflated point probe without offset it equals <see cref="Point"/>.
        /// </summary>
        public readonly Vector2 CenterOfMass;

        /// <summary>Where along the sweep the contact happens: 0 at <see cref="SweepQuery.Start"/>, 1 at <see cref="SweepQuery.End"/> (Box2D/Unity convention).</summary>
        public readonly float Fraction;

        /// <summary>Opaque id of the surface, chosen by the caster (the Unity layer maps it back to the Collider2D; reference casters use the shape index).</summary>
        public readonly int SurfaceId;

        /// <summary>True when the probe already touched or overlapped the surface at the start of the sweep (then <see cref="Fraction"/> is 0).</summary>
        public readonly bool StartedInside;

        /// <summary>
        /// Velocity of the surface's material point at <see cref="Point"/> at the moment of contact (world units per second):
        /// zero for a static surface, the default. A caster of moving surfaces sets it on its exact hits; the fixed-step model
        /// measures the approach to the surface against it where the engine stops the body at its time of impact.
        /// </summary>
        public readonly Vector2 SurfaceVelocity;

        /// <summary>
        /// True for the answer to a time-of-impact question (<see cref="SweepQuery.ImpactTolerance"/>) given as the engine's
        /// own time-of-impact solver stops the body: <see cref="Fraction"/> is the solver's stop, where the separation is
        /// within the solver's tolerance of its target, not where the probe inflated by <see cref="SweepQuery.Inflation"/>
        /// touches; the fixed-step model takes it as it is. False for every other hit.
        /// </summary>
        public readonly bool IsTimeOfImpactStop;

        /// <summary>Creates a hit on a static surface.</summary>
        /// <param name="point">Contact point on the surface.</param>
        /// <param name="normal">Unit normal from the surface toward the probe.</param>
        /// <param name="centerOfMass">Path point (centre of mass) at contact.</param>
        /// <param name="fraction">Fraction of the sweep travelled at contact, in [0, 1].</param>
        /// <param name="surfaceId">Caster-chosen id of the surface.</param>
        /// <param name="startedInside">True when the probe started touching or inside the surface.</param>
        public CastHit(Vector2 point, Vector2 normal, Vector2 centerOfMass, float fraction, int surfaceId, bool startedInside)
            : this(point, normal, centerOfMass, fraction, surfaceId, startedInside, Vector2.Zero)
        {
        }

        /// <summary>Creates a hit on a surface moving with <paramref name="surfaceVelocity"/> at the contact point.</summary>
        /// <param name="point">Contact point on the surface.</param>
        /// <param name="normal">Unit normal from the surface toward the probe.</param>
        /// <param name="centerOfMass">Path point (centre of mass) at contact.</param>
        /// <param name="fraction">Fraction of the sweep travelled at contact, in [0, 1].</param>
        /// <param name="surfaceId">Caster-chosen id of the surface.</param>
        /// <param name="startedInside">True when the probe started touching or inside the surface.</param>
        /// <param name="surfaceVelocity">Velocity of the surface at the contact point then (world units per second).</param>
        public CastHit(Vector2 point, Vector2 normal, Vector2 centerOfMass, float fraction, int surfaceId, bool startedInside, Vector2 surfaceVelocity)
        {
            Point = point;
            Normal = normal;
            CenterOfMass = centerOfMass;
            Fraction = fraction;
            SurfaceId = surfaceId;
            StartedInside = startedInside;
            SurfaceVelocity = surfaceVelocity;
            IsTimeOfImpactStop = false;
        }

        CastHit(Vector2 point, Vector2 normal, Vector2 centerOfMass, float fraction, int surfaceId)
            : this(point, normal, centerOfMass, fraction, surfaceId, false, Vector2.Zero)
        {
            IsTimeOfImpactStop = true;
        }

        /// <summary>
        /// The answer to a time-of-impact question where the engine's time-of-impact solver stops the body against a static
        /// surface (see <see cref="IsTimeOfImpactStop"/>).
        /// </summary>
        /// <param name="point">The surface's closest point to the probe at the stop.</param>
        /// <param name="normal">Unit normal from that point toward the probe.</param>
        /// <param name="centerOfMass">Path point (centre of mass) at the stop.</param>
        /// <param name="fraction">Fraction of the sweep travelled at the stop, in (0, 1).</param>
        /// <param name="surfaceId">Caster-chosen id of the surface.</param>
        /// <returns>The hit, with <see cref="IsTimeOfImpactStop"/> true.</returns>
        public static CastHit TimeOfImpactStop(Vector2 point, Vector2 normal, Vector2 centerOfMass, float fraction, int surfaceId) =>
            new CastHit(point, normal, centerOfMass, fraction, surfaceId);
    }
}
