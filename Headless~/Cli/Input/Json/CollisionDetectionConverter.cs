using System;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>Reads <c>body.collisionDetection</c>: "continuous" or "discrete" (Unity's CollisionDetectionMode2D).</summary>
    internal sealed class CollisionDetectionConverter : JsonConverter<CollisionDetection?>
    {
        public override bool HandleNull => true;

        public override CollisionDetection? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
        {
            if (reader.TokenType == JsonTokenType.String)
            {
                if (reader.ValueTextEquals(Names.Of(CollisionDetection.Continuous))) return CollisionDetection.Continuous;
                if (reader.ValueTextEquals(Names.Of(CollisionDetection.Discrete))) return CollisionDetection.Discrete;
            }
            throw new ScenarioJsonException("expected \"continuous\" or \"discrete\", got " + JsonToken.Describe(ref reader));
        }

        public override void Write(Utf8JsonWriter writer, CollisionDetection? value, JsonSerializerOptions options) =>
            writer.WriteStringValue(Names.Of(value.Value));
    }
}
