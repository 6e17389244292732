using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Engine-free 2D geometry for <see cref="ReferenceCaster"/>: edge chains, circles, oriented boxes and convex polygons,
    /// behind a bounding-volume hierarchy. Build it once (adding allocates), then query it as often as needed: casts never
    /// allocate and any number of threads may cast concurrently, as long as nobody adds shapes at the same time.
    /// Surface ids are 1-based in add order (0 means "none").
    /// </summary>
    public sealed class ReferenceWorld
    {
        /// <summary>Largest coordinate or size magnitude accepted (world units); casts beyond it return false.</summary>
        public const float MaxCoordinate = 1e9f;

        readonly PrimitiveStore m_Store = new PrimitiveStore();
        readonly PrimitiveBvh m_Index = new PrimitiveBvh();
        readonly object m_BuildLock = new object();
        volatile bool m_IndexStale;
        ReferenceShapeKind[] m_Kind = new ReferenceShapeKind[8];
        int[] m_FirstPoint = new int[8];
        int[] m_PointCount = new int[8];
        float[] m_Radius = new float[8];
        bool[] m_TwoSided = new bool[8];
        int m_SegmentCount;
        Vector2 m_BoundsMin = new Vector2(float.PositiveInfinity);
        Vector2 m_BoundsMax = new Vector2(float.NegativeInfinity);

        /// <summary>Creates an empty world.</summary>
        public ReferenceWorld()
        {
        }

        /// <summary>How many shapes were added; the valid surface ids are 1 … this.</summary>
        public int ShapeCount { get; private set; }

        /// <summary>How many edge-chain segments were added, over all chains.</summary>
        public int SegmentCount => m_SegmentCount;

        internal PrimitiveStore Store => m_Store;

        internal PrimitiveBvh Index => m_Index;

        /// <summary>
        /// Adds an open polyline; all its segments share the returned surface id. A one-sided chain blocks only from its front,
        /// the left of the direction of travel along the points (ground listed with increasing x faces up).
        /// </summary>
        /// <param name="points">At least 2 points (world units), no two consecutive ones equal.</param>
        /// <param name="twoSided">True (the default, like Unity's EdgeCollider2D) to block from both sides.</param>
        /// <returns>The chain's surface id.</returns>
        /// <exception cref="ArgumentException">Fewer than 2 points, a non-finite or out-of-range point, or a zero-length segment.</exception>
        public int AddEdgeChain(ReadOnlySpan<Vector2> points, bool twoSided = true)
        {
            Require(points.Length >= 2 ? null : $"An edge chain needs at least 2 points, got {points.Length}.", nameof(points));
            Require(ShapeValidation.CheckPoints(points, "Edge chain"), nameof(points));
            for (int i = 0; i + 1 < points.Length; i++)
                Require(points[i] == points[i + 1] ? $"Edge chain points {i} and {i + 1} coincide (a zero-length segment)." : null, nameof(points));

            int id = BeginShape(ReferenceShapeKind.EdgeChain, points, 0f, twoSided, out int first);
            for (int i = 0; i + 1 < points.Length; i++)
                m_Store.Add(first + i, 2, 0f, id, !twoSided);

            m_SegmentCount += points.Length - 1;
            return EndShape(id);
        }

        /// <summary>Adds a solid circle.</summary>
        /// <param name="center">Centre (world units).</param>
        /// <param name="radius">Radius (world units), in (0, <see cref="MaxCoordinate"/>].</param>
        /// <returns>The circle's surface id.</returns>
        /// <exception cref="ArgumentException">A non-finite or out-of-range value, or a radius that is not positive.</exception>
        public int AddCircle(Vector2 center, float radius)
        {
            Require(FiniteMath.IsWithin(center, MaxCoordinate) ? null : $"Circle centre ({center.X}, {center.Y}) is not finite or out of range.", nameof(center));
            Require(radius > 0f && radius <= MaxCoordinate ? null : $"Circle radius must be in (0, {MaxCoordinate}] world units, got {radius}.", nameof(radius));
            Span<Vector2> one = stackalloc Vector2[1];
            one[0] = center;
            int id = BeginShape(ReferenceShapeKind.Circle, one, radius, true, out int first);
            m_Store.Add(first, 1, radius, id, false);
            return EndShape(id);
        }

        /// <summary>Adds a solid oriented rectangle.</summary>
        /// <param name="center">Centre (world units).</param>
        /// <param name="size">Full width and height before rotation (world units), each in (0, <see cref="MaxCoordinate"/>].</param>
        /// <param name="angleDegrees">Rotation, counter-clockwise, in degrees.</param>
        /// <returns>The box's surface id.</returns>
        /// <exception cref="ArgumentException">A non-finite or out-of-range value, or a size component that is not positive.</exception>
        public int AddBox(Vector2 center, Vector2 size, float angleDegrees)
        {
            Require(FiniteMath.IsWithin(center, MaxCoordinate) ? null : $"Box centre ({center.X}, {center.Y}) is not finite or out of range.", nameof(center));
            Require(size.X > 0f && size.Y > 0f && size.X <= MaxCoordinate && size.Y <= MaxCoordinate
                ? null : $"Box size ({size.X}, {size.Y}) must have both components in (0, {MaxCoordinate}] world units.", nameof(size));
            Require(FiniteMath.IsFinite(angleDegrees) ? null : $"Box angle must be finite, got {angleDegrees}.", nameof(angleDegrees));
            double radians = angleDegrees * (Math.PI / 180.0);
            var ux = new Vector2((float)Math.Cos(radians), (float)Math.Sin(radians)) * (0.5f * size.X);
            var uy = new Vector2(-(float)Math.Sin(radians), (float)Math.Cos(radians)) * (0.5f * size.Y);
            Span<Vector2> corners = stackalloc Vector2[4];
            corners[0] = center - ux - uy; // counter-clockwise, as a rotation keeps the winding
            corners[1] = center + ux - uy;
            corners[2] = center + ux + uy;
            corners[3] = center - ux + uy;
            Require(ShapeValidation.CheckPoints(corners, "Box corner"), nameof(center));
            int id = BeginShape(ReferenceShapeKind.Box, corners, 0f, true, out int first);
            m_Store.Add(first, 4, 0f, id, false);
            return EndShape(id);
        }

        /// <summary>Adds a solid convex polygon (stored counter-clockwise whatever the input winding).</summary>
        /// <param name="points">3 to 8 vertices in order around the polygon (world units), either winding; collinear vertices are allowed.</param>
        /// <returns>The polygon's surface id.</returns>
        /// <exception cref="ArgumentException">Wrong vertex count, a non-finite or out-of-range vertex, a non-convex, self-intersecting or zero-area polygon.</exception>
        public int AddPolygon(ReadOnlySpan<Vector2> points)
        {
            Require(points.Length >= 3 && points.Length <= ConvexSweep.k_MaxTargetVertices
                ? null : $"A polygon needs 3 to {ConvexSweep.k_MaxTargetVertices} vertices, got {points.Length}.", nameof(points));
            Require(ShapeValidation.CheckPoints(points, "Polygon"), nameof(points));
            Require(ShapeValidation.CheckConvex(points, out bool clockwise), nameof(points));
            Span<Vector2> ccw = stackalloc Vector2[points.Length];
            for (int i = 0; i < points.Length; i++)
                ccw[i] = clockwise ? points[points.Length - 1 - i] : points[i];

            int id = BeginShape(ReferenceShapeKind.Polygon, ccw, 0f, true, out int first);
            m_Store.Add(first, points.Length, 0f, id, false);
            return EndShape(id);
        }

        /// <summary>What the surface id names; <see cref="ReferenceShapeKind.None"/> for 0 or an unknown id.</summary>
        /// <param name="surfaceId">A surface id returned by an Add method.</param>
        /// <returns>The shape's kind.</returns>
        internal ReferenceShapeKind GetShapeKind(int surfaceId) => IsValid(surfaceId) ? m_Kind[surfaceId - 1] : ReferenceShapeKind.None;

        /// <summary>
        /// The shape's points (world units): a chain's points in order, a box's 4 or a polygon's vertices counter-clockwise,
        /// a circle's centre. Empty for an unknown id. The view is valid until the next Add.
        /// </summary>
        /// <param name="surfaceId">A surface id returned by an Add method.</param>
        /// <returns>A read-only view of the stored points.</returns>
        public ReadOnlySpan<Vector2> GetShapePoints(int surfaceId) =>
            IsValid(surfaceId)
                ? new ReadOnlySpan<Vector2>(m_Store.Points, m_FirstPoint[surfaceId - 1], m_PointCount[surfaceId - 1])
                : ReadOnlySpan<Vector2>.Empty;

        /// <summary>A circle's radius (world units); 0 for other shapes and unknown ids.</summary>
        /// <param name="surfaceId">A surface id returned by an Add method.</param>
        /// <returns>The radius.</returns>
        public float GetShapeRadius(int surfaceId) => IsValid(surfaceId) ? m_Radius[surfaceId - 1] : 0f;

        /// <summary>False for a one-sided edge chain (and unknown ids); true for two-sided chains and every solid shape.</summary>
        /// <param name="surfaceId">A surface id returned by an Add method.</param>
        /// <returns>Whether the shape blocks from both sides.</returns>
        public bool IsTwoSided(int surfaceId) => IsValid(surfaceId) && m_TwoSided[surfaceId - 1];

        /// <summary>Axis-aligned bounds of every shape (world units, circles included whole).</summary>
        /// <param name="min">Lower-left corner; zero when empty.</param>
        /// <param name="max">Upper-right corner; zero when empty.</param>
        /// <returns>False when the world is empty.</returns>
        public bool TryGetBounds(out Vector2 min, out Vector2 max)
        {
            bool any = ShapeCount > 0;
            min = any ? m_BoundsMin : default;
            max = any ? m_BoundsMax : default;
            return any;
        }

        /// <summary>Builds the spatial index now. Optional: the first cast after an Add does it otherwise (without allocating).</summary>
        public void BuildIndex() => EnsureIndex();

        /// <summary>Rebuilds the index once after adds; double-checked so concurrent first casts build it exactly once.</summary>
        internal void EnsureIndex()
        {
            if (!m_IndexStale)
                return;

            lock (m_BuildLock)
            {
                if (m_IndexStale)
                {
                    m_Index.Build(m_Store);
                    m_IndexStale = false;
                }
            }
        }

        bool IsValid(int surfaceId) => surfaceId >= 1 && surfaceId <= ShapeCount;

        int BeginShape(ReferenceShapeKind kind, ReadOnlySpan<Vector2> points, float radius, bool twoSided, out int first)
        {
            if (ShapeCount == m_Kind.Length)
            {
                int capacity = 2 * ShapeCount;
                Array.Resize(ref m_Kind, capacity);
                Array.Resize(ref m_FirstPoint, capacity);
                Array.Resize(ref m_PointCount, capacity);
                Array.Resize(ref m_Radius, capacity);
                Array.Resize(ref m_TwoSided, capacity);
            }

            first = m_Store.AddPoints(points);
            for (int i = 0; i < points.Length; i++)
            {
                m_BoundsMin = Vector2.Min(m_BoundsMin, points[i] - new Vector2(radius, radius));
                m_BoundsMax = Vector2.Max(m_BoundsMax, points[i] + new Vector2(radius, radius));
            }

            int index = ShapeCount;
            m_Kind[index] = kind;
            m_FirstPoint[index] = first;
            m_PointCount[index] = points.Length;
            m_Radius[index] = radius;
            m_TwoSided[index] = twoSided;
            ShapeCount = index + 1;
            return ShapeCount;
        }

        int EndShape(int id)
        {
            m_Index.Reserve(m_Store.Count);
            m_IndexStale = true;
            return id;
        }

        static void Require(string problem, string parameter)
        {
            if (problem != null)
                throw new ArgumentException(problem, parameter);
        }
    }
}
