using System;

namespace Touchdown.Cli
{
    /// <summary>Checks a scenario's <c>body</c> and builds its <see cref="BodySpec"/> with the reference casters' probe shape.</summary>
    internal static class BodyBuilder
    {
        public static BodySpec Build(BodyModel m, string path, LaunchState plain)
        {
            var body = new BodySpec
            {
                Position = m.Position,
                Velocity = m.Velocity ?? System.Numerics.Vector2.Zero,
                HasVelocity = m.Velocity.HasValue,
                Material = Materials.Of(m.Friction, m.Restitution, path),
                GravityScale = m.GravityScale ?? plain.GravityScale,
                LinearDamping = Range.Check(m.LinearDamping ?? plain.LinearDamping, JsonPathText.Member(path, "linearDamping"), 0f,
                    PredictionLimits.MaxLinearDamping, "a damping (per second)"),
                CollisionDetection = m.CollisionDetection ?? PredictionSettings.Default.CollisionDetection,
            };
            string shapePath = JsonPathText.Member(path, "shape");
            body.Shape = Shape(ScenarioBuilder.Required(m.Shape, shapePath, typeof(ShapeModel)), shapePath);
            return body;
        }

        static ProbeShape Shape(ShapeModel m, string path)
        {
            var fields = new FieldSet(path, "a " + m.Type + " body shape");
            fields.Add("radius", m.Radius.HasValue).Add("size", m.Size.HasValue);
            try
            {
                switch (m.Type)
                {
                    case "point":
                        fields.Allow();
                        return ProbeShape.Point;
                    case "circle":
                        fields.Allow("radius");
                        return ProbeShape.Circle(Range.Positive(fields.Require(m.Radius, "radius"), JsonPathText.Member(path, "radius")));
                    case "box":
                        fields.Allow("size");
                        return ProbeShape.Box(Range.PositiveSize(fields.Require(m.Size, "size"), JsonPathText.Member(path, "size")));
                    case "capsule":
                        fields.Allow("size");
                        return ProbeShape.Capsule(Range.PositiveSize(fields.Require(m.Size, "size"), JsonPathText.Member(path, "size")));
                    default:
                        throw new InputException(JsonPathText.Member(path, "type"),
                            "unknown body shape type \"" + m.Type + "\" (expected point, circle, box or capsule)");
                }
            }
            catch (ArgumentException e)
            {
                throw new InputException(path, "rejected by the reference casters: " + CoreMessage.Of(e));
            }
        }
    }
}
