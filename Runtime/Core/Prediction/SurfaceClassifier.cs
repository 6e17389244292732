using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>Classifies a surface normal as ground, wall or ceiling relative to "up".</summary>
    internal static class SurfaceClassifier
    {
        /// <summary>Angle between <paramref name="normal"/> and <paramref name="up"/> in degrees, [0, 180]; 0 for a zero or non-finite normal.</summary>
        /// <param name="normal">Surface normal (any length).</param>
        /// <param name="up">Unit up direction.</param>
        /// <returns>Degrees.</returns>
        public static float AngleFromUp(Vector2 normal, Vector2 up)
        {
            float length = normal.Length();
            if (!(length > 0f) || float.IsInfinity(length))
                return 0f;
            float cosine = Math.Max(-1f, Math.Min(1f, Vector2.Dot(normal / length, up)));
            return (float)(Math.Acos(cosine) * (180.0 / Math.PI));
        }

        /// <summary>
        /// Ground when the angle from up is at most <paramref name="maxGroundAngle"/>, ceiling when it is at least
        /// 180° − <paramref name="maxGroundAngle"/>, wall in between.
        /// </summary>
        /// <param name="angleFromUp">Degrees from up, [0, 180].</param>
        /// <param name="maxGroundAngle">Steepest walkable slope, degrees.</param>
        /// <returns>The surface kind.</returns>
        public static SurfaceKind Classify(float angleFromUp, float maxGroundAngle)
        {
            if (angleFromUp <= maxGroundAngle)
                return SurfaceKind.Ground;
            if (angleFromUp >= 180f - maxGroundAngle)
                return SurfaceKind.Ceiling;
            return SurfaceKind.Wall;
        }
    }
}
