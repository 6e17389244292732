using System;
using System.Globalization;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>
    /// Reads a number as the core's 32-bit float. JSON has no NaN or infinity; a number beyond the float range (±3.4e38) would
    /// become infinite, so it is rejected as out of range instead of being rounded.
    /// </summary>
    internal sealed class FloatConverter : JsonConverter<float>
    {
        public override bool HandleNull => true;

        public override float Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) => ReadFloat(ref reader, "");

        public override void Write(Utf8JsonWriter writer, float value, JsonSerializerOptions options) => writer.WriteNumberValue(value);

        /// <summary>The float at the reader; a problem is reported at <paramref name="subPath"/> below the value being read.</summary>
        public static float ReadFloat(ref Utf8JsonReader reader, string subPath)
        {
            if (reader.TokenType != JsonTokenType.Number)
                throw new ScenarioJsonException("expected a number, got " + JsonToken.Describe(ref reader), subPath);
            if (!reader.TryGetDouble(out double d) || double.IsInfinity(d) || Math.Abs(d) > float.MaxValue)
                throw new ScenarioJsonException("expected a number within the 32-bit float range (\u00b1"
                    + float.MaxValue.ToString("R", CultureInfo.InvariantCulture) + "), got " + JsonToken.Raw(ref reader), subPath);
            return (float)d;
        }
    }

    /// <summary>An optional float: absent is null, but an explicit <c>null</c> is rejected (leave the field out instead).</summary>
    internal sealed class OptionalFloatConverter : JsonConverter<float?>
    {
        public override bool HandleNull => true;

        public override float? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) => FloatConverter.ReadFloat(ref reader, "");

        public override void Write(Utf8JsonWriter writer, float? value, JsonSerializerOptions options) => writer.WriteNumberValue(value.Value);
    }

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
