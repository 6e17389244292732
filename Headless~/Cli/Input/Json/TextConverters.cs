using System;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>Reads a string; null, other types and escapes that are not valid text (an unpaired surrogate) are rejected.</summary>
    internal sealed class TextConverter : JsonConverter<string>
    {
        public override bool HandleNull => true;

        public override string Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
        {
            if (reader.TokenType != JsonTokenType.String)
                throw new ScenarioJsonException("expected a string, got " + JsonToken.Describe(ref reader));
            try
            {
                return reader.GetString();
            }
            catch (InvalidOperationException)
            {
                throw new ScenarioJsonException("not valid text (an unpaired surrogate escape such as \\ud800)");
            }
        }

        public override void Write(Utf8JsonWriter writer, string value, JsonSerializerOptions options) => writer.WriteStringValue(value);
    }

    /// <summary>Reads an optional <c>true</c> or <c>false</c>; an explicit null is rejected.</summary>
    internal sealed class FlagConverter : JsonConverter<bool?>
    {
        public override bool HandleNull => true;

        public override bool? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
        {
            if (reader.TokenType == JsonTokenType.True) return true;
            if (reader.TokenType == JsonTokenType.False) return false;
            throw new ScenarioJsonException("expected true or false, got " + JsonToken.Describe(ref reader));
        }

        public override void Write(Utf8JsonWriter writer, bool? value, JsonSerializerOptions options) => writer.WriteBooleanValue(value.Value);
    }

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
