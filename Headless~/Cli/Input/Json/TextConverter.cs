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
}
