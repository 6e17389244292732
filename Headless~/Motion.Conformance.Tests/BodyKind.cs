namespace Touchdown.Motion.Conformance.Tests
{
    /// <summary>The body shapes the conformance scenes use.</summary>
    public enum BodyKind
    {
        /// <summary>A circle of radius 0.25.</summary>
        Circle,

        /// <summary>A vertical capsule 0.5 wide and 1 tall.</summary>
        Capsule,

        /// <summary>A 0.5 × 0.5 box.</summary>
        Box,
    }
}
