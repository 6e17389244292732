using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Gravity as a platformer controller applies it: the body's effective gravity scaled by one multiplier while
    /// rising (moving against gravity) and another while falling, and a terminal speed along gravity.
    /// With both multipliers 1 and no terminal speed it is plain Rigidbody2D gravity.
    /// </summary>
    internal readonly struct ControllerGravity
    {
        /// <summary>Effective gravity g = world gravity × gravityScale (world units per second²).</summary>
        public readonly Vector2 Gravity;

        /// <summary>Unit vector along <see cref="Gravity"/> ("down"); zero when gravity is zero.</summary>
        public readonly Vector2 Down;

        /// <summary>|g| (world units per second²).</summary>
        public readonly float Magnitude;

        /// <summary>Multiplier while rising.</summary>
        public readonly float RiseMultiplier;

        /// <summary>Multiplier while falling (or at rest along gravity).</summary>
        public readonly float FallMultiplier;

        /// <summary>Largest speed along <see cref="Down"/> (world units per second); +∞ for none.</summary>
        public readonly float TerminalSpeed;

        /// <summary>Builds the gravity of <paramref name="launch"/> with the controller tweaks of <paramref name="settings"/>.</summary>
        /// <param name="launch">Supplies gravity × gravityScale.</param>
        /// <param name="settings">Supplies the multipliers and terminal speed.</param>
        public ControllerGravity(in LaunchState launch, in PredictionSettings settings)
        {
            Gravity = launch.EffectiveGravity;
            // In double: a float Length() squares the components and underflows to 0 below about 1e-19.
            double magnitude = System.Math.Sqrt((double)Gravity.X * Gravity.X + (double)Gravity.Y * Gravity.Y);
            Magnitude = (float)magnitude;
            Down = magnitude > 0.0 ? new Vector2((float)(Gravity.X / magnitude), (float)(Gravity.Y / magnitude)) : Vector2.Zero;
            RiseMultiplier = settings.RiseGravityMultiplier;
            FallMultiplier = settings.FallGravityMultiplier;
            TerminalSpeed = settings.HasTerminalSpeed ? settings.TerminalSpeed : float.PositiveInfinity;
        }

        /// <summary>"Up", the direction surfaces are judged against: −<see cref="Down"/>, or +Y when gravity is zero.</summary>
        public Vector2 Up => Down != Vector2.Zero ? -Down : Vector2.UnitY;

        /// <summary>Largest acceleration magnitude the controller applies (world units per second²); bounds how far the path bends.</summary>
        public float MaxAcceleration => Magnitude * System.Math.Max(RiseMultiplier, FallMultiplier);

        /// <summary>True when the body is moving against gravity.</summary>
        /// <param name="velocity">Current velocity.</param>
        /// <returns>True while rising.</returns>
        public bool IsRising(Vector2 velocity) => Vector2.Dot(velocity, Down) < 0f;

        /// <summary>The gravity acceleration for a body moving with <paramref name="velocity"/>.</summary>
        /// <param name="velocity">Current velocity.</param>
        /// <returns>g × the rise or fall multiplier.</returns>
        public Vector2 AccelerationFor(Vector2 velocity) => Gravity * (IsRising(velocity) ? RiseMultiplier : FallMultiplier);

        /// <summary>Removes any speed along <see cref="Down"/> beyond <see cref="TerminalSpeed"/>; leaves the sideways part alone.</summary>
        /// <param name="velocity">Velocity to clamp.</param>
        /// <returns>The clamped velocity.</returns>
        public Vector2 ClampToTerminal(Vector2 velocity)
        {
            float along = Vector2.Dot(velocity, Down);
            return along > TerminalSpeed ? velocity - (along - TerminalSpeed) * Down : velocity;
        }
    }
}
