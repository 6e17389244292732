using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// The sample's one place that converts between <see cref="Vector2"/> and the engine-free helpers' System.Numerics vector
    /// (internal: the sample adds no extension methods to Unity types for the rest of a project).
    /// </summary>
    static class NumericsConversions
    {
        /// <summary>The same vector as System.Numerics.</summary>
        public static NVector2 ToNumerics(this Vector2 v) => new NVector2(v.x, v.y);

        /// <summary>The same vector as UnityEngine.</summary>
        public static Vector2 ToUnity(this NVector2 v) => new Vector2(v.X, v.Y);
    }
}
