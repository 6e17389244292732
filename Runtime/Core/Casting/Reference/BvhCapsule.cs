using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The rest of a <see cref="PrimitiveBvh"/> node, read only when the node is small beside the probe: the axis of its
    /// bounding capsule (thickness in <see cref="BvhNode.Thickness"/>) and the primitive a hit on that capsule names.
    /// </summary>
    internal struct BvhCapsule
    {
        /// <summary>One end of the axis: the subtree's extreme vertex along the box's longer side.</summary>
        internal Vector2 AxisA;

        /// <summary>The other end of the axis.</summary>
        internal Vector2 AxisB;

        /// <summary>Unit normal of the axis ((0, 1) for a point), for <see cref="CapsuleBound.ParallelogramEntry"/>.</summary>
        internal Vector2 Across;

        /// <summary>The subtree's first primitive (its leftmost leaf's first entry).</summary>
        internal int AnyPrimitive;

        /// <summary>The surface id every primitive of the subtree shares, or 0 when they belong to several shapes.</summary>
        internal int SingleSurface;
    }
}
