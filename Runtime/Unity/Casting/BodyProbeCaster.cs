namespace Touchdown
{
    /// <summary>
    /// The probe of a <see cref="LandingPredictor"/> as one caster type: the body's attached colliders
    /// (<see cref="PhysicsColliderCaster"/>) or the serialized primitive (<see cref="PhysicsShapeCaster"/>), chosen once when it is
    /// built. Every prediction, bounce sequence and jump plan casts through it (wrapped in <see cref="MovingPlatformCaster{TInner}"/>),
    /// so the choice is made in one place. A struct used through generic constraints: never boxed, allocation-free.
    /// </summary>
    internal readonly struct BodyProbeCaster : ISegmentCaster
    {
        readonly PhysicsColliderCaster m_Colliders;
        readonly PhysicsShapeCaster m_Primitive;
        readonly bool m_UsesColliders;

        BodyProbeCaster(in PhysicsColliderCaster colliders, in PhysicsShapeCaster primitive, bool usesColliders)
        {
            m_Colliders = colliders;
            m_Primitive = primitive;
            m_UsesColliders = usesColliders;
        }

        /// <summary>Casts the body's attached colliders.</summary>
        /// <param name="colliders">The caster over the gathered collider shapes.</param>
        /// <returns>The probe caster.</returns>
        public static BodyProbeCaster OfColliders(in PhysicsColliderCaster colliders) => new BodyProbeCaster(colliders, default, true);

        /// <summary>Casts one primitive shape.</summary>
        /// <param name="primitive">The caster over the shape.</param>
        /// <returns>The probe caster.</returns>
        public static BodyProbeCaster OfPrimitive(in PhysicsShapeCaster primitive) => new BodyProbeCaster(default, primitive, false);

        /// <inheritdoc />
        public bool SupportsProbe => m_UsesColliders ? m_Colliders.SupportsProbe : m_Primitive.SupportsProbe;

        /// <inheritdoc />
        public bool Cast(in SweepQuery query, out CastHit hit) =>
            m_UsesColliders ? m_Colliders.Cast(query, out hit) : m_Primitive.Cast(query, out hit);
    }
}
