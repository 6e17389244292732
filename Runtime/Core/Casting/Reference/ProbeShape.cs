using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The body swept along each query of a <see cref="ReferenceCaster"/>, centred on the path point and never rotated.
    /// Every query grows it by <see cref="SweepQuery.Inflation"/> in all directions (a rounded shape).
    /// <c>default(ProbeShape)</c> is <see cref="Point"/>. Making one never throws: a negative, non-finite or too large size gives
    /// a probe that is not <see cref="IsValid"/>, which a <see cref="ReferenceCaster"/> reports as unsupported
    /// (<see cref="LandingStatus.UnsupportedProbe"/>).
    /// </summary>
    public readonly struct ProbeShape
    {
        readonly bool m_Valid;

        ProbeShape(CastShape kind, float radius, Vector2 size)
        {
            Kind = kind;
            Radius = radius;
            Size = size;
            m_Valid = IsLength(size.X) && IsLength(size.Y) && IsLength(radius);
        }

        /// <summary>A point probe: a ray (or a circle of the query's inflation).</summary>
        public static ProbeShape Point => default;

        /// <summary>What kind of body this is: <see cref="CastShape.Ray"/> (a point), circle, box or capsule; never <see cref="CastShape.AttachedColliders"/>.</summary>
        public CastShape Kind { get; }

        /// <summary>Rounding radius (world units): the circle's radius, the capsule's width / 2, 0 for a point or a box.</summary>
        public float Radius { get; }

        /// <summary>Full width and height of the body's bounding box (world units): 0 for a point, 2·radius for a circle.</summary>
        public Vector2 Size { get; }

        /// <summary>
        /// True when every length is finite and in [0, <see cref="ReferenceWorld.MaxCoordinate"/>] (the point probe always is).
        /// Predictions with an invalid probe return <see cref="LandingStatus.UnsupportedProbe"/>, casting nothing.
        /// </summary>
        public bool IsValid => Kind == CastShape.Ray || m_Valid;

        /// <summary>A circle probe.</summary>
        /// <param name="radius">Radius in world units, in [0, <see cref="ReferenceWorld.MaxCoordinate"/>]; 0 behaves like a point.</param>
        /// <returns>The probe.</returns>
        public static ProbeShape Circle(float radius) => new ProbeShape(CastShape.Circle, radius, new Vector2(2f * radius, 2f * radius));

        /// <summary>An axis-aligned box probe. A zero width or height gives a segment, both zero a point.</summary>
        /// <param name="size">Full width and height in world units, each in [0, <see cref="ReferenceWorld.MaxCoordinate"/>].</param>
        /// <returns>The probe.</returns>
        public static ProbeShape Box(Vector2 size) => new ProbeShape(CastShape.Box, 0f, size);

        /// <summary>
        /// A vertical capsule probe: two half-circles of radius width / 2 joined by straight sides.
        /// A height at or below the width gives a circle of radius width / 2 (then <see cref="Size"/> keeps what was passed).
        /// </summary>
        /// <param name="size">Total width and height in world units, each in [0, <see cref="ReferenceWorld.MaxCoordinate"/>].</param>
        /// <returns>The probe.</returns>
        public static ProbeShape Capsule(Vector2 size) => new ProbeShape(CastShape.Capsule, 0.5f * size.X, size);

        static bool IsLength(float value) => FiniteMath.IsFinite(value) && value >= 0f && value <= ReferenceWorld.MaxCoordinate;
    }
}
