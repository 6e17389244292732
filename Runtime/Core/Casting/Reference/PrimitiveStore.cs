using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The convex primitives of a <see cref="ReferenceWorld"/>, struct-of-arrays: every chain segment, circle, box and polygon
    /// as a core of 1, 2 or up to 8 points (shared in <see cref="Points"/>) plus a radius, with its padded bounding box.
    /// Grows only while shapes are added; read-only (and so safe for concurrent readers) afterwards.
    /// </summary>
    internal sealed class PrimitiveStore
    {
        internal Vector2[] Points = new Vector2[16];
        internal int PointCount;

        internal int[] First = new int[16];
        internal int[] VertexCount = new int[16];
        internal float[] Radius = new float[16];
        internal int[] SurfaceId = new int[16];
        internal bool[] OneSided = new bool[16];
        internal Vector2[] Min = new Vector2[16];
        internal Vector2[] Max = new Vector2[16];
        internal Vector2[] BoundCenter = new Vector2[16];
        internal float[] BoundRadius = new float[16];
        internal int Count;

        /// <summary>Appends <paramref name="points"/> and returns the index of the first.</summary>
        internal int AddPoints(ReadOnlySpan<Vector2> points)
        {
            int first = PointCount;
            if (PointCount + points.Length > Points.Length)
                Array.Resize(ref Points, Math.Max(PointCount + points.Length, 2 * Points.Length));

            points.CopyTo(new Span<Vector2>(Points, PointCount, points.Length));
            PointCount += points.Length;
            return first;
        }

        /// <summary>Appends a primitive over <paramref name="vertexCount"/> stored points starting at <paramref name="first"/>.</summary>
        internal void Add(int first, int vertexCount, float radius, int surfaceId, bool oneSided)
        {
            if (Count == First.Length)
            {
                int capacity = 2 * Count;
                Array.Resize(ref First, capacity);
                Array.Resize(ref VertexCount, capacity);
                Array.Resize(ref Radius, capacity);
                Array.Resize(ref SurfaceId, capacity);
                Array.Resize(ref OneSided, capacity);
                Array.Resize(ref Min, capacity);
                Array.Resize(ref Max, capacity);
                Array.Resize(ref BoundCenter, capacity);
                Array.Resize(ref BoundRadius, capacity);
            }

            Vector2 min = Points[first];
            Vector2 max = min;
            for (int i = 1; i < vertexCount; i++)
            {
                min = Vector2.Min(min, Points[first + i]);
                max = Vector2.Max(max, Points[first + i]);
            }

            // Pad by the radius and a little more than float rounding, so box tests in the index never cull a true contact.
            float pad = radius + 1e-5f + 1e-6f * Math.Max(Math.Max(Math.Abs(min.X), Math.Abs(min.Y)), Math.Max(Math.Abs(max.X), Math.Abs(max.Y)));
            First[Count] = first;
            VertexCount[Count] = vertexCount;
            Radius[Count] = radius;
            SurfaceId[Count] = surfaceId;
            OneSided[Count] = oneSided;
            Min[Count] = min - new Vector2(pad, pad);
            Max[Count] = max + new Vector2(pad, pad);

            // A bounding circle (box centre, farthest vertex, grown by the radius and the same pad) for the query's
            // bound on when a probe can first reach a primitive much smaller than itself.
            Vector2 centre = 0.5f * (min + max);
            float farthest = 0f;
            for (int i = 0; i < vertexCount; i++)
                farthest = Math.Max(farthest, Vector2.Distance(Points[first + i], centre));

            BoundCenter[Count] = centre;
            BoundRadius[Count] = farthest + pad;
            Count++;
        }
    }
}
