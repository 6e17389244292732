using System;
using System.Globalization;
using System.Numerics;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>Reads a point or vector written <c>[x, y]</c>; a bad component is reported at its index (<c>velocity[1]</c>).</summary>
    internal sealed class Vector2Converter : JsonConverter<Vector2>
    {
        public override bool HandleNull => true;

        public override Vector2 Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) => ReadVector(ref reader, "");

        public override void Write(Utf8JsonWriter writer, Vector2 value, JsonSerializerOptions options)
        {
            writer.WriteStartArray();
            writer.WriteNumberValue(value.X);
            writer.WriteNumberValue(value.Y);
            writer.WriteEndArray();
        }

        /// <summary>The <c>[x, y]</c> at the reader, which is left on its closing bracket.</summary>
        public static Vector2 ReadVector(ref Utf8JsonReader reader, string subPath)
        {
            if (reader.TokenType != JsonTokenType.StartArray)
                throw new ScenarioJsonException("expected [x, y], got " + JsonToken.Describe(ref reader), subPath);
            var xy = new float[2];
            int count = 0;
            while (reader.Read() && reader.TokenType != JsonTokenType.EndArray)
            {
                if (count < 2)
                    xy[count] = FloatConverter.ReadFloat(ref reader, subPath + "[" + count.ToString(CultureInfo.InvariantCulture) + "]");
                else
                    reader.Skip();
                count++;
            }
            if (count != 2)
                throw new ScenarioJsonException("expected [x, y] (2 numbers), got " + count + (count == 1 ? " element" : " elements"), subPath);
            return new Vector2(xy[0], xy[1]);
        }
    }
}
