using System.Numerics;

namespace Touchdown
{
    /// <summary>The <see cref="ISurfaceMotion"/> of a world where nothing moves: every surface velocity is zero.</summary>
    internal struct StaticSurfaces : ISurfaceMotion
    {
        /// <summary>Always zero.</summary>
        /// <param name="surfaceId">Ignored.</param>
        /// <param name="point">Ignored.</param>
        /// <param name="time">Ignored.</param>
        /// <returns><see cref="Vector2.Zero"/>.</returns>
        public Vector2 GetSurfaceVelocity(int surfaceId, Vector2 point, float time) => Vector2.Zero;
    }
}
