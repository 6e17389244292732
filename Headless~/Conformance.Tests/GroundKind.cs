namespace Touchdown.Conformance
{
    /// <summary>The static shapes a scene holds.</summary>
    public enum GroundKind
    {
        /// <summary>An open polyline blocking from both sides.</summary>
        TwoSidedChain,
        /// <summary>An open polyline blocking from its front only.</summary>
        OneSidedChain,
        /// <summary>A rotated box.</summary>
        Box,
        /// <summary>A circle.</summary>
        Circle,
        /// <summary>A convex polygon of 3 to 8 vertices.</summary>
        Polygon,
    }
}
