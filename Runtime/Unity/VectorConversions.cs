using NVector2 = System.Numerics.Vector2;

namespace Touchdown
{
    /// <summary>
    /// The one place where the core's <see cref="System.Numerics.Vector2"/> meets <see cref="UnityEngine.Vector2"/>.
    /// Both are two packed floats; the conversion copies the components and never allocates.
    /// </summary>
    internal static class VectorConversions
    {
        /// <summary>Unity vector to the core's vector type.</summary>
        /// <param name="value">Any value; NaN and infinities are copied as they are.</param>
        /// <returns>The same components as a <see cref="System.Numerics.Vector2"/>.</returns>
        public static NVector2 ToNumerics(this UnityEngine.Vector2 value) => new NVector2(value.x, value.y);

        /// <summary>Core vector to Unity's vector type.</summary>
        /// <param name="value">Any value; NaN and infinities are copied as they are.</param>
        /// <returns>The same components as a <see cref="UnityEngine.Vector2"/>.</returns>
        public static UnityEngine.Vector2 ToUnity(this NVector2 value) => new UnityEngine.Vector2(value.X, value.Y);
    }
}
