using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    // Finiteness and range checks of the animation helpers (the core keeps its own internal copy; this assembly sees only
    // the core's public API).
    static class Finite
    {
        public static bool IsFinite(float value) => float.IsFinite(value);

        public static bool IsFinite(Vector2 value) => float.IsFinite(value.X) && float.IsFinite(value.Y);

        public static bool IsWithin(Vector2 value, float limit) =>
            IsFinite(value) && System.Math.Abs(value.X) <= limit && System.Math.Abs(value.Y) <= limit;
    }
}
