using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// How fast the surface under a contact moves: implemented by casters of moving terrain
    /// (the headless scenarios' moving terrain, the Unity layer's moving platforms, or your own) so that contacts are solved on the velocity relative to the surface.
    /// Implementations must not allocate or throw.
    /// </summary>
    public interface ISurfaceMotion
    {
        /// <summary>Velocity of the surface's material point at <paramref name="point"/> (world units per second); zero for static surfaces.</summary>
        /// <param name="surfaceId">The caster's surface id of the hit.</param>
        /// <param name="point">A point on the surface (world units) at <paramref name="time"/>.</param>
        /// <param name="time">Seconds from the prediction start.</param>
        /// <returns>The surface velocity there.</returns>
        Vector2 GetSurfaceVelocity(int surfaceId, Vector2 point, float time);
    }
}
