namespace Touchdown
{
    /// <summary>
    /// Materials indexed by surface id (index = id, so a <see cref="ReferenceWorld"/>'s 1-based ids index it directly),
    /// with one material for every id the array does not cover or that holds an invalid material. A null array gives the
    /// same material to every surface.
    /// </summary>
    internal readonly struct SurfaceMaterialTable : ISurfaceMaterials
    {
        readonly SurfaceMaterial[] m_ById;
        readonly SurfaceMaterial m_Fallback;

        /// <summary>Creates a table.</summary>
        /// <param name="byId">Material of surface id i at index i (index 0 unused); may be null. Not copied: later edits are seen.</param>
        /// <param name="fallback">Material of every other surface.</param>
        public SurfaceMaterialTable(SurfaceMaterial[] byId, SurfaceMaterial fallback)
        {
            m_ById = byId;
            m_Fallback = fallback;
        }

        /// <summary>A table that gives <paramref name="material"/> to every surface.</summary>
        /// <param name="material">The material of every surface.</param>
        /// <returns>The table.</returns>
        public static SurfaceMaterialTable Uniform(SurfaceMaterial material) => new SurfaceMaterialTable(null, material);

        /// <summary>The material of <paramref name="surfaceId"/>.</summary>
        /// <param name="surfaceId">A surface id.</param>
        /// <returns>The stored material, or the fallback.</returns>
        public SurfaceMaterial GetMaterial(int surfaceId)
        {
            if (m_ById != null && surfaceId >= 0 && surfaceId < m_ById.Length && m_ById[surfaceId].IsValid)
                return m_ById[surfaceId];
            return m_Fallback;
        }
    }
}
