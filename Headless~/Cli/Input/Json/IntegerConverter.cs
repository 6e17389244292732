using System;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>Reads a whole number (<c>500</c> or <c>5e2</c>, not <c>2.5</c>) that fits in an int.</summary>
    internal sealed class IntegerConverter : JsonConverter<int>
    {
        public override bool HandleNull => true;

        public override int Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
        {
            if (reader.TokenType != JsonTokenType.Number)
                throw new ScenarioJsonException("expected an integer, got " + JsonToken.Describe(ref reader));
            if (!reader.TryGetDouble(out double d) || Math.Floor(d) != d)
                throw new ScenarioJsonException("expected an integer, got " + JsonToken.Raw(ref reader));
            if (d < int.MinValue || d > int.MaxValue)
                throw new ScenarioJsonException("expected an integer in [" + int.MinValue + ", " + int.MaxValue + "], got " + JsonToken.Raw(ref reader));
            return (int)d;
        }

        public override void Write(Utf8JsonWriter writer, int value, JsonSerializerOptions options) => writer.WriteNumberValue(value);
    }
}
