using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Terrain that moves during the prediction: the shapes of a <see cref="ReferenceWorld"/>, given at their pose at the
    /// prediction start, carried with a constant linear velocity and turning at a constant angular velocity about a pivot
    /// that moves with them. A point x of the mover (given at time 0) is at time t at
    /// <code>
    ///   x(t) = pivot + u·t + R(ω·t)·(x − pivot)
    /// </code>
    /// as a Box2D kinematic body with these velocities moves (its position advances h·u and its angle h·ω per step).
    /// </summary>
    internal readonly struct TerrainMover
    {
        /// <summary>The mover's shapes at their pose at the prediction start (world units).</summary>
        public readonly ReferenceWorld World;

        /// <summary>Linear velocity u (world units per second).</summary>
        public readonly Vector2 Velocity;

        /// <summary>Angular velocity ω about <see cref="Pivot"/> (degrees per second, counter-clockwise; Unity's <c>Rigidbody2D.angularVelocity</c>).</summary>
        public readonly float AngularVelocity;

        /// <summary>The point the mover turns about, at the prediction start (world units); it moves with <see cref="Velocity"/>.</summary>
        public readonly Vector2 Pivot;

        /// <summary>Added to the ids of <see cref="World"/> to form the ids the caster reports (so they stay unique across movers).</summary>
        public readonly int SurfaceIdOffset;

        /// <summary>Creates a mover.</summary>
        /// <param name="world">The mover's shapes at their pose at the prediction start.</param>
        /// <param name="velocity">Linear velocity (world units per second).</param>
        /// <param name="angularVelocity">Angular velocity (degrees per second, counter-clockwise).</param>
        /// <param name="pivot">Centre of the rotation at the prediction start (world units).</param>
        /// <param name="surfaceIdOffset">Added to <paramref name="world"/>'s surface ids in reported hits.</param>
        public TerrainMover(ReferenceWorld world, Vector2 velocity, float angularVelocity = 0f, Vector2 pivot = default, int surfaceIdOffset = 0)
        {
            World = world;
            Velocity = velocity;
            AngularVelocity = angularVelocity;
            Pivot = pivot;
            SurfaceIdOffset = surfaceIdOffset;
        }

        /// <summary>ω in radians per second.</summary>
        public float AngularVelocityRadians => AngularVelocity * (float)(Math.PI / 180.0);

        /// <summary>True when the world is set and every value is finite.</summary>
        public bool IsValid =>
            World != null && FiniteMath.IsFinite(Velocity) && FiniteMath.IsFinite(AngularVelocity) && FiniteMath.IsFinite(Pivot);

        /// <summary>Where the mover's point <paramref name="point"/> (given at the prediction start) is at <paramref name="time"/>.</summary>
        /// <param name="point">A point of the mover at time 0 (world units).</param>
        /// <param name="time">Seconds from the prediction start.</param>
        /// <returns>The point's position then (world units).</returns>
        public Vector2 PositionOf(Vector2 point, float time) => Pivot + Velocity * time + Rotate(point - Pivot, AngularVelocityRadians * time);

        /// <summary>Velocity of the mover's material point that is at <paramref name="point"/> at <paramref name="time"/>: u + ω × (x − pivot(t)).</summary>
        /// <param name="point">A world point at <paramref name="time"/> (world units).</param>
        /// <param name="time">Seconds from the prediction start.</param>
        /// <returns>The velocity (world units per second).</returns>
        public Vector2 VelocityAt(Vector2 point, float time)
        {
            Vector2 r = point - (Pivot + Velocity * time);
            float w = AngularVelocityRadians;
            return Velocity + new Vector2(-w * r.Y, w * r.X);
        }

        /// <summary>Rotates <paramref name="v"/> by <paramref name="radians"/> counter-clockwise.</summary>
        internal static Vector2 Rotate(Vector2 v, float radians)
        {
            if (radians == 0f)
                return v;
            float c = (float)Math.Cos(radians), s = (float)Math.Sin(radians);
            return new Vector2(c * v.X - s * v.Y, s * v.X + c * v.Y);
        }
    }
}
