using System;
using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// A critically damped spring that smooths a moving 2D target (foot targets, hip offsets) without overshoot or lag spikes.
    /// <see cref="Step"/> uses the exact solution of the spring's equation, so the result does not depend on how a time span is
    /// split into frames. A value type with no allocation; it never throws and never produces NaN from a finite target.
    /// </summary>
    public struct CriticalSpring2D
    {
        /// <summary>
        /// ω·h for the half-life h: the root of (1 + x)·e^(−x) = 1/2, i.e. starting at rest, the distance to a fixed target halves
        /// after one half-life. Found by Newton iteration on that equation.
        /// </summary>
        public const float HalfLifeToOmega = 1.6783469900166607f;

        /// <summary>Current position (world units).</summary>
        public Vector2 Position;

        /// <summary>Current velocity (world units per second).</summary>
        public Vector2 Velocity;

        /// <summary>
        /// Seconds for the distance to a fixed target to halve, starting at rest (&gt; 0). Zero, negative, NaN or infinite
        /// disables smoothing: <see cref="Step"/> then snaps to the target and stops.
        /// </summary>
        public float HalfLife;

        /// <summary>Creates a spring at rest at <paramref name="position"/>.</summary>
        /// <param name="position">Start position (world units).</param>
        /// <param name="halfLife">Seconds for the distance to a fixed target to halve, from rest (&gt; 0).</param>
        public CriticalSpring2D(Vector2 position, float halfLife)
        {
            Position = position;
            Velocity = Vector2.Zero;
            HalfLife = halfLife;
        }

        /// <summary>Angular frequency ω = <see cref="HalfLifeToOmega"/> / <see cref="HalfLife"/> (radians per second); 0 when <see cref="HalfLife"/> is not usable.</summary>
        public float Omega => HalfLife > 0f && !float.IsInfinity(HalfLife) ? HalfLifeToOmega / HalfLife : 0f;

        /// <summary>Puts the spring at rest at <paramref name="position"/> (a teleport: no smoothing toward it).</summary>
        /// <param name="position">New position (world units).</param>
        public void Reset(Vector2 position)
        {
            Position = position;
            Velocity = Vector2.Zero;
        }

        /// <summary>
        /// Advances the spring by <paramref name="deltaTime"/> toward <paramref name="target"/> (held fixed over the step).
        /// <list type="bullet">
        /// <item><description><paramref name="deltaTime"/> ≤ 0 or NaN: nothing changes.</description></item>
        /// <item><description>Non-finite <paramref name="target"/>: nothing changes.</description></item>
        /// <item><description>Unusable <see cref="HalfLife"/>, a non-finite state, or a result that would not be finite (e.g. infinite
        /// <paramref name="deltaTime"/>): the spring snaps to the target at rest.</description></item>
        /// </list>
        /// </summary>
        /// <param name="target">Where the spring is pulled (world units).</param>
        /// <param name="deltaTime">Seconds to advance.</param>
        /// <returns>The new <see cref="Position"/>.</returns>
        public Vector2 Step(Vector2 target, float deltaTime)
        {
            if (!(deltaTime > 0f) || !Finite.IsFinite(target))
                return Position;
            double omega = Omega;
            if (omega <= 0.0 || float.IsInfinity(deltaTime) || !Finite.IsFinite(Position) || !Finite.IsFinite(Velocity))
                return Snap(target);

            // Critical damping: x'' = −ω²·e − 2ω·x' with e = x − target. The exact solution from (e0, v0) is
            //   e(t) = (e0 + j·t)·e^(−ωt),   v(t) = (v0 − ω·j·t)·e^(−ωt),   j = v0 + ω·e0,
            // a decaying exponential times a line: from rest (v0 = 0) e(t) = e0·(1 + ωt)·e^(−ωt) shrinks monotonically and
            // never changes sign, so a fixed target is approached without overshoot. Each axis evolves independently.
            double t = deltaTime;
            double decay = Math.Exp(-omega * t);
            double ex = (double)Position.X - target.X, ey = (double)Position.Y - target.Y;
            double jx = Velocity.X + omega * ex, jy = Velocity.Y + omega * ey;
            var position = new Vector2((float)(target.X + (ex + jx * t) * decay), (float)(target.Y + (ey + jy * t) * decay));
            var velocity = new Vector2((float)((Velocity.X - omega * jx * t) * decay), (float)((Velocity.Y - omega * jy * t) * decay));
            if (!Finite.IsFinite(position) || !Finite.IsFinite(velocity))
                return Snap(target);

            Position = position;
            Velocity = velocity;
            return position;
        }

        Vector2 Snap(Vector2 target)
        {
            Position = target;
            Velocity = Vector2.Zero;
            return target;
        }
    }
}
