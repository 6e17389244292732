namespace Touchdown.Conformance
{
    /// <summary>The body shapes the core sweeps, each with its Box2D counterpart (see <see cref="BodyMapping"/>).</summary>
    public enum BodyKind
    {
        /// <summary>A point probe; in Box2D a circle of radius 0.01 (a point with a polygon's skin).</summary>
        Point,
        /// <summary>A circle of <see cref="Scene.Radius"/>.</summary>
        Circle,
        /// <summary>A vertical capsule of width 2·<see cref="Scene.Radius"/> and height <see cref="Scene.Height"/>.</summary>
        Capsule,
        /// <summary>An axis-aligned box of <see cref="Scene.Width"/> × <see cref="Scene.Height"/>.</summary>
        Box,
    }
}
