namespace Touchdown
{
    /// <summary>
    /// Looks up the material of a surface hit by a caster, by the caster's <see cref="CastHit.SurfaceId"/>. Consumed through a
    /// generic constraint (<c>where TMaterials : ISurfaceMaterials</c>), so struct implementations are never boxed.
    /// Implementations must not allocate or throw.
    /// </summary>
    public interface ISurfaceMaterials
    {
        /// <summary>The material of surface <paramref name="surfaceId"/>; a default for ids it does not know.</summary>
        /// <param name="surfaceId">The caster's surface id (0 never names a surface).</param>
        /// <returns>The surface's friction, bounciness and combine modes.</returns>
        SurfaceMaterial GetMaterial(int surfaceId);
    }
}
