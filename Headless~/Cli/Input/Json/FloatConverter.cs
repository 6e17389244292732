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
}
