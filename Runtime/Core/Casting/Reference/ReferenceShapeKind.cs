namespace Touchdown
{
    /// <summary>What a surface id of a <see cref="ReferenceWorld"/> names (for drawing and inspection).</summary>
    internal enum ReferenceShapeKind
    {
        /// <summary>No such shape (the id is 0 or beyond <see cref="ReferenceWorld.ShapeCount"/>).</summary>
        None = 0,

        /// <summary>An open polyline added by <see cref="ReferenceWorld.AddEdgeChain"/>.</summary>
        EdgeChain = 1,

        /// <summary>A solid circle added by <see cref="ReferenceWorld.AddCircle"/>.</summary>
        Circle = 2,

        /// <summary>A solid oriented rectangle added by <see cref="ReferenceWorld.AddBox"/>.</summary>
        Box = 3,

        /// <summary>A solid convex polygon added by <see cref="ReferenceWorld.AddPolygon"/>.</summary>
        Polygon = 4,
    }
}
