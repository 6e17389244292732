using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>Where one foot should be planted and how it should be turned. Always finite.</summary>
    public readonly struct FootTarget
    {
        /// <summary>Foot target on the surface (world units): the probe's hit point, or the tangent-line point when the probe hit nothing.</summary>
        public readonly Vector2 Position;

        /// <summary>Unit surface normal under the foot: the hit's normal, or the landing normal when nothing was hit.</summary>
        public readonly Vector2 Normal;

        /// <summary>
        /// The foot's world rotation about Z (radians, counterclockwise positive, in [−π, π]) that turns +Y onto <see cref="Normal"/>:
        /// 0 on ground facing +Y, +π/6 on a 30° slope rising to the right.
        /// </summary>
        public readonly float Rotation;

        /// <summary>True when the probe found a surface; false when the foot was left on the landing's tangent line.</summary>
        public readonly bool HitSurface;

        /// <summary>The caster's id of the surface under the foot; 0 when <see cref="HitSurface"/> is false.</summary>
        public readonly int SurfaceId;

        /// <summary>Creates a foot target.</summary>
        /// <param name="position">Foot position (world units).</param>
        /// <param name="normal">Unit surface normal under the foot.</param>
        /// <param name="rotation">World Z rotation turning +Y onto the normal (radians).</param>
        /// <param name="hitSurface">True when a surface was found under the foot.</param>
        /// <param name="surfaceId">Caster id of that surface, or 0.</param>
        public FootTarget(Vector2 position, Vector2 normal, float rotation, bool hitSurface, int surfaceId)
        {
            Position = position;
            Normal = normal;
            Rotation = rotation;
            HitSurface = hitSurface;
            SurfaceId = surfaceId;
        }
    }
}
