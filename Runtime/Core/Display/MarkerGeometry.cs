using System;
using System.Numerics;

namespace Touchdown.Display
{
    /// <summary>
    /// The landing marker's frame and shape. The marker is drawn in a local frame whose +Y is the surface normal and +X the
    /// surface tangent, so the editor sets one matrix (rotation <see cref="UpAngleDegrees"/> about +Z) and draws a fixed shape.
    /// </summary>
    internal static class MarkerGeometry
    {
        /// <summary>
        /// The counter-clockwise rotation about +Z (degrees, (−180, 180]) that turns +Y onto <paramref name="normal"/>.
        /// A rotation by θ maps (0, 1) to (−sin θ, cos θ), so θ = atan2(−n.x, n.y); the normal need not be unit length.
        /// A zero, NaN or infinite normal gives 0 (the marker stays upright).
        /// </summary>
        /// <param name="normal">Surface normal, pointing from the surface toward the body.</param>
        /// <returns>The angle in degrees.</returns>
        public static float UpAngleDegrees(Vector2 normal)
        {
            if (!FiniteMath.IsFinite(normal) || (normal.X == 0f && normal.Y == 0f))
                return 0f;
            // 0 − x rather than −x: a straight-down normal (±0, −1) must give +180, and atan2(−0, −1) is −180.
            return (float)(Math.Atan2(0.0 - normal.X, normal.Y) * (180.0 / Math.PI));
        }

        /// <summary>
        /// Point <paramref name="index"/> of <paramref name="count"/> around the landing pad, a unit circle lying on the surface seen
        /// slightly from above: (cos θ, <paramref name="flatten"/>·sin θ) with θ = 2π·index/count, in the marker's local frame
        /// (x along the tangent, y along the normal). Drawn as a closed strip it reads as a disc on the ground.
        /// </summary>
        /// <param name="index">Point index, any integer (taken modulo <paramref name="count"/>).</param>
        /// <param name="count">Points around the pad (below 1 counts as 1).</param>
        /// <param name="flatten">Height-to-width ratio of the pad's outline, [0, 1] (0: a flat line on the surface; 1: a circle).</param>
        /// <returns>The point, at unit radius.</returns>
        public static Vector2 PadPoint(int index, int count, float flatten)
        {
            if (count < 1)
                count = 1;
            double angle = 2.0 * Math.PI * (index % count) / count;
            return new Vector2((float)Math.Cos(angle), flatten * (float)Math.Sin(angle));
        }
    }
}
