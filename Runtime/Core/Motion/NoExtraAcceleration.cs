using System.Numerics;

namespace Touchdown
{
    /// <summary>The hook that adds nothing: plain Rigidbody2D motion. Used by the overloads that take no hook.</summary>
    internal struct NoExtraAcceleration : IAccelerationHook
    {
        /// <summary>Always zero.</summary>
        /// <param name="time">Ignored.</param>
        /// <param name="position">Ignored.</param>
        /// <param name="velocity">Ignored.</param>
        /// <returns><see cref="Vector2.Zero"/>.</returns>
        public Vector2 GetAcceleration(float time, Vector2 position, Vector2 velocity) => Vector2.Zero;
    }
}
