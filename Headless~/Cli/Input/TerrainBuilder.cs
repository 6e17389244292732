using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>Checks one element of a scenario's <c>terrain</c> and builds its <see cref="TerrainSpec"/>.</summary>
    internal static class TerrainBuilder
    {
        /// <summary>Most vertices of a polygon, as in Unity's physics (Box2D's b2_maxPolygonVertices) and the reference casters.</summary>
        public const int MaxPolygonVertices = 8;

        /// <summary>Fastest turn accepted (degrees per second): a full turn per physics step at 100 Hz and more is no platform.</summary>
        const float k_MaxAngularVelocity = 36000f;

        public static TerrainSpec Build(TerrainModel m, string path)
        {
            var fields = new FieldSet(path, "a " + m.Type + " terrain shape");
            fields.Add("points", m.Points != null).Add("twoSided", m.TwoSided.HasValue).Add("center", m.Center.HasValue)
                .Add("size", m.Size.HasValue).Add("angle", m.Angle.HasValue).Add("radius", m.Radius.HasValue);
            var shape = new TerrainSpec
            {
                Path = path,
                Material = Materials.Of(m.Friction, m.Restitution, path),
                Velocity = Range.Speed(m.Velocity ?? Vector2.Zero, JsonPathText.Member(path, "velocity")),
                AngularVelocity = Range.Check(m.AngularVelocity ?? 0f, JsonPathText.Member(path, "angularVelocity"), -k_MaxAngularVelocity,
                    k_MaxAngularVelocity, "an angular velocity (degrees per second)"),
            };
            switch (m.Type)
            {
                case "edge-chain":
                    fields.Allow("points", "twoSided");
                    shape.Kind = TerrainKind.EdgeChain;
                    shape.Points = Points(fields.RequireObject(m.Points, "points"), JsonPathText.Member(path, "points"), 2, int.MaxValue, false);
                    // Solid from both sides unless told otherwise, like Unity's EdgeCollider2D and the reference casters.
                    shape.TwoSided = m.TwoSided ?? true;
                    break;
                case "box":
                    fields.Allow("center", "size", "angle");
                    shape.Kind = TerrainKind.Box;
                    shape.Center = Range.Coordinate(fields.Require(m.Center, "center"), JsonPathText.Member(path, "center"));
                    shape.Size = Range.PositiveSize(fields.Require(m.Size, "size"), JsonPathText.Member(path, "size"));
                    shape.Angle = m.Angle ?? 0f;
                    break;
                case "circle":
                    fields.Allow("center", "radius");
                    shape.Kind = TerrainKind.Circle;
                    shape.Center = Range.Coordinate(fields.Require(m.Center, "center"), JsonPathText.Member(path, "center"));
                    shape.Radius = Range.Positive(fields.Require(m.Radius, "radius"), JsonPathText.Member(path, "radius"));
                    break;
                case "polygon":
                    fields.Allow("points");
                    shape.Kind = TerrainKind.Polygon;
                    shape.Points = Points(fields.RequireObject(m.Points, "points"), JsonPathText.Member(path, "points"), 3, MaxPolygonVertices, true);
                    break;
                default:
                    throw new InputException(JsonPathText.Member(path, "type"),
                        "unknown terrain type \"" + m.Type + "\" (expected edge-chain, box, circle or polygon)");
            }
            shape.Pivot = Pivot(shape);
            return shape;
        }

        /// <summary>What a moving shape turns about: a box's or circle's centre, else the middle of its points' bounds.</summary>
        static Vector2 Pivot(TerrainSpec shape)
        {
            if (shape.Kind == TerrainKind.Box || shape.Kind == TerrainKind.Circle) return shape.Center;
            Vector2 min = shape.Points[0], max = shape.Points[0];
            foreach (Vector2 p in shape.Points)
            {
                min = Vector2.Min(min, p);
                max = Vector2.Max(max, p);
            }
            return (min + max) / 2;
        }

        /// <summary>
        /// Between <paramref name="min"/> and <paramref name="max"/> points in range, no point repeating the one before it (nor,
        /// for a <paramref name="closed"/> outline, the last repeating the first). Convexity is the core's to judge (SceneWorld).
        /// </summary>
        static Vector2[] Points(Vector2[] points, string path, int min, int max, bool closed)
        {
            int count = points.Length;
            if (count < min || count > max)
            {
                string range = max == int.MaxValue ? "at least " + Range.Format(min) : Range.Format(min) + " to " + Range.Format(max);
                throw new InputException(path, "expected " + range + " points, got " + Range.Format(count));
            }
            for (int i = 0; i < count; i++)
            {
                string at = JsonPathText.Index(path, i);
                Range.Coordinate(points[i], at);
                if (i > 0 && points[i] == points[i - 1])
                    throw new InputException(at, "repeats the previous point (zero-length edge)");
            }
            if (closed && points[count - 1] == points[0])
                throw new InputException(JsonPathText.Index(path, count - 1), "repeats the first point (do not close the polygon yourself)");
            return points;
        }
    }
}
