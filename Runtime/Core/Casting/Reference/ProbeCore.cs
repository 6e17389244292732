using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// A <see cref="ProbeShape"/> as a convex proxy: a core of 1, 2 or 4 offsets from the probe centre plus a rounding radius.
    /// Every probe shape is centrally symmetric, so the core equals its own negation −B that the Minkowski difference needs;
    /// it is listed counter-clockwise from its lowest (then leftmost) vertex, as <see cref="ConvexSweep"/> expects.
    /// </summary>
    internal readonly struct ProbeCore
    {
        internal readonly Vector2 V0, V1, V2, V3;
        internal readonly int Count;
        internal readonly float Radius;
        internal readonly Vector2 HalfExtent;

        /// <summary>A unit normal of a 2-point core's segment (default otherwise), for <see cref="CapsuleBound.ParallelogramEntry"/>.</summary>
        internal readonly Vector2 Across;

        ProbeCore(int count, Vector2 v0, Vector2 v1, Vector2 v2, Vector2 v3, float radius, Vector2 halfExtent)
        {
            Count = count;
            V0 = v0;
            V1 = v1;
            V2 = v2;
            V3 = v3;
            Radius = radius;
            HalfExtent = halfExtent;
            Vector2 along = v1 - v0;
            float length = along.Length();
            Across = count == 2 && length > 0f ? new Vector2(-along.Y, along.X) / length : default;
        }

        internal static ProbeCore From(in ProbeShape shape)
        {
            Vector2 half = 0.5f * shape.Size;
            switch (shape.Kind)
            {
                case CastShape.Circle:
                    return Single(shape.Radius);
                case CastShape.Capsule:
                {
                    float r = shape.Radius;
                    float a = half.Y - r; // half-length of the capsule's inner segment
                    if (!(a > 0f))
                        return Single(r);

                    return new ProbeCore(2, new Vector2(0f, -a), new Vector2(0f, a), default, default, r, new Vector2(r, half.Y));
                }
                case CastShape.Box:
                    if (half.X > 0f && half.Y > 0f)
                    {
                        return new ProbeCore(
                            4, new Vector2(-half.X, -half.Y), new Vector2(half.X, -half.Y), new Vector2(half.X, half.Y),
                            new Vector2(-half.X, half.Y), 0f, half);
                    }

                    if (half.Y > 0f)
                        return new ProbeCore(2, new Vector2(0f, -half.Y), new Vector2(0f, half.Y), default, default, 0f, half);

                    if (half.X > 0f)
                        return new ProbeCore(2, new Vector2(-half.X, 0f), new Vector2(half.X, 0f), default, default, 0f, half);

                    return Single(0f);
                default:
                    return Single(0f);
            }
        }

        /// <summary>Copies the core into <paramref name="vertices"/> (at least 4 long) and returns its vertex count.</summary>
        internal int CopyTo(Span<Vector2> vertices)
        {
            vertices[0] = V0;
            vertices[1] = V1;
            vertices[2] = V2;
            vertices[3] = V3;
            return Count;
        }

        static ProbeCore Single(float radius) =>
            new ProbeCore(1, Vector2.Zero, default, default, default, radius, new Vector2(radius, radius));
    }
}
