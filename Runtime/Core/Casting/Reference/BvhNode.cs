using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// What a walk of a <see cref="PrimitiveBvh"/> reads at every node: its box, the sizes that decide whether its bounding
    /// capsule (<see cref="BvhCapsule"/>, stored apart, read only for small nodes) is consulted, and where its children or
    /// primitives are. 32 bytes, so a pair of siblings shares about one cache line.
    /// </summary>
    internal struct BvhNode
    {
        /// <summary>Lower corner of the box holding every primitive of the subtree (radius and rounding pad included).</summary>
        internal Vector2 Min;

        /// <summary>Upper corner of that box.</summary>
        internal Vector2 Max;

        /// <summary>Radius of the bounding disc about the box centre, reaching the box's corners.</summary>
        internal float Radius;

        /// <summary>The farthest any primitive of the subtree reaches from its bounding capsule's axis (radius and a rounding pad included).</summary>
        internal float Thickness;

        /// <summary>A leaf's first entry in <see cref="PrimitiveBvh.Order"/>, or an inner node's first child.</summary>
        internal int First;

        /// <summary>Primitives in a leaf; 0 for an inner node.</summary>
        internal int Count;
    }
}
