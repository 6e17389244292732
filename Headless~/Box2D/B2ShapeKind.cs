namespace Touchdown.Box2D
{
    /// <summary>The fixture shapes the shim creates.</summary>
    public enum B2ShapeKind
    {
        /// <summary><c>b2CircleShape</c>.</summary>
        Circle = 0,
        /// <summary><c>b2PolygonShape</c> (3–8 vertices, convex hull taken by Box2D, skin = <see cref="B2ShapeDef.Radius"/>).</summary>
        Polygon = 1,
        /// <summary><c>b2EdgeShape</c>, two-sided, or one-sided with ghost vertices.</summary>
        Edge = 2,
        /// <summary><c>b2ChainShape::CreateChain</c> (one-sided: solid on the right of the vertex order).</summary>
        Chain = 3,
        /// <summary><c>b2ChainShape::CreateLoop</c>.</summary>
        ChainLoop = 4,
    }
}
