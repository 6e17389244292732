namespace Touchdown
{
    /// <summary>
    /// Sweeps several <see cref="ProbeShape2D"/>s together (the body's attached colliders, rebuilt by
    /// <see cref="ProbeShape2D.TryFromCollider"/>) and reports the earliest contact of any of them.
    /// </summary>
    /// <remarks>
    /// Why not <c>Rigidbody2D.Cast</c>: it casts the attached colliders and skips them itself, but in Unity 2022.3 it can only start
    /// from the body's current pose, and a prediction sweeps from every future step's pose; Unity 6's positional overload fills a
    /// <c>List</c> and does not exist in 2022.3. Rebuilding each collider as the equivalent primitive query works from any pose in both
    /// versions. Limits: Polygon, Edge, Composite and custom colliders are not supported (the probe reports unsupported, never a wrong
    /// answer), a box's edge radius is treated as a larger square-cornered box, and the body's rotation is held at its launch value.
    /// </remarks>
    internal readonly struct PhysicsColliderCaster : ISegmentCaster
    {
        readonly PhysicsCastContext m_Context;
        readonly ProbeShape2D[] m_Shapes;
        readonly int m_Count;

        /// <summary>Creates a caster over the first <paramref name="count"/> shapes of a caller-owned array (not copied).</summary>
        /// <param name="context">The shared scene, filter and buffer, already begun. Null makes the probe unsupported.</param>
        /// <param name="shapes">The shapes; offsets are from the probe centre (the body's centre of mass).</param>
        /// <param name="count">How many shapes to use; 0, or more than the array holds, makes the probe unsupported.</param>
        public PhysicsColliderCaster(PhysicsCastContext context, ProbeShape2D[] shapes, int count)
        {
            m_Context = context;
            m_Shapes = shapes;
            m_Count = count;
        }

        /// <summary>How many shapes are swept.</summary>
        public int Count => m_Count;

        /// <inheritdoc />
        public bool SupportsProbe
        {
            get
            {
                if (m_Context == null || m_Shapes == null || m_Count < 1 || m_Count > m_Shapes.Length)
                    return false;
                for (int i = 0; i < m_Count; i++)
                {
                    if (!m_Shapes[i].IsValid)
                        return false;
                }
                return true;
            }
        }

        /// <inheritdoc />
        public bool Cast(in SweepQuery query, out CastHit hit)
        {
            hit = default;
            if (!SupportsProbe)
                return false;
            bool found = false;
            for (int i = 0; i < m_Count; i++)
            {
                if (!m_Context.Sweep(m_Shapes[i], query, out CastHit candidate))
                    continue;
                // Earliest over every shape, in both modes: the solver skips the path before a conservative hit's fraction,
                // so that fraction must not be later than any shape's first contact.
                if (!found || candidate.Fraction < hit.Fraction)
                {
                    hit = candidate;
                    found = true;
                }
            }
            return found;
        }
    }
}
