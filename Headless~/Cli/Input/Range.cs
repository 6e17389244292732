using System.Globalization;

namespace Touchdown.Cli
{
    /// <summary>Range checks with the "expected ... in [min, max], got ..." message.</summary>
    internal static class Range
    {
        public static float Check(float value, string path, float min, float max, string what)
        {
            if (!(value >= min && value <= max))
                throw new InputException(path, "expected " + what + " in [" + Format(min) + ", " + Format(max) + "], got " + Format(value));
            return value;
        }

        public static float Positive(float value, string path)
        {
            if (!(value > 0f)) throw new InputException(path, "expected a positive number, got " + Format(value));
            return value;
        }

        /// <summary>A <c>[width, height]</c> with both components positive; a bad one is reported at its index.</summary>
        public static System.Numerics.Vector2 PositiveSize(System.Numerics.Vector2 size, string path)
        {
            Positive(size.X, JsonPathText.Index(path, 0));
            Positive(size.Y, JsonPathText.Index(path, 1));
            return size;
        }

        /// <summary>A point within the reference casters' range, ±<see cref="ReferenceWorld.MaxCoordinate"/> world units.</summary>
        public static System.Numerics.Vector2 Coordinate(System.Numerics.Vector2 point, string path)
        {
            for (int i = 0; i < 2; i++)
            {
                float c = i == 0 ? point.X : point.Y;
                if (!(System.Math.Abs(c) <= ReferenceWorld.MaxCoordinate))
                    throw new InputException(JsonPathText.Index(path, i), "expected a coordinate within \u00b1" + Format(ReferenceWorld.MaxCoordinate)
                        + " world units (the reference casters' range), got " + Format(c));
            }
            return point;
        }

        /// <summary>A velocity whose components lie within ±<see cref="ReferenceWorld.MaxCoordinate"/> world units per second.</summary>
        public static System.Numerics.Vector2 Speed(System.Numerics.Vector2 velocity, string path)
        {
            Check(velocity.X, JsonPathText.Index(path, 0), -ReferenceWorld.MaxCoordinate, ReferenceWorld.MaxCoordinate, "a speed (world units per second)");
            Check(velocity.Y, JsonPathText.Index(path, 1), -ReferenceWorld.MaxCoordinate, ReferenceWorld.MaxCoordinate, "a speed (world units per second)");
            return velocity;
        }

        public static string Format(float value) => value.ToString("R", CultureInfo.InvariantCulture);

        public static string Format(int value) => value.ToString(CultureInfo.InvariantCulture);
    }
}
