namespace Touchdown
{
    /// <summary>
    /// Sweeps one <see cref="ProbeShape2D"/> (ray, circle, capsule or box) through a PhysicsScene2D for the core solver:
    /// <c>LandingSolver.Predict(launch, settings, ref caster)</c>. A struct consumed through a generic constraint, so it is never boxed;
    /// every cast reuses the context's buffer and allocates nothing. See <see cref="PhysicsCastContext"/> for the hit rules.
    /// </summary>
    internal readonly struct PhysicsShapeCaster : ISegmentCaster
    {
        readonly PhysicsCastContext m_Context;
        readonly ProbeShape2D m_Shape;

        /// <summary>Creates a caster; cheap enough to build per prediction.</summary>
        /// <param name="context">The shared scene, filter and buffer, already <see cref="PhysicsCastContext.Begin"/>-ed. Null makes the probe unsupported.</param>
        /// <param name="shape">What to sweep.</param>
        public PhysicsShapeCaster(PhysicsCastContext context, ProbeShape2D shape)
        {
            m_Context = context;
            m_Shape = shape;
        }

        /// <summary>The swept shape.</summary>
        public ProbeShape2D Shape => m_Shape;

        /// <inheritdoc />
        public bool SupportsProbe => m_Context != null && m_Shape.IsValid;

        /// <inheritdoc />
        public bool Cast(in SweepQuery query, out CastHit hit)
        {
            if (m_Context == null)
            {
                hit = default;
                return false;
            }
            return m_Context.Sweep(m_Shape, query, out hit);
        }
    }
}
