using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>Reads an array of <c>[x, y]</c> points; a bad point is reported at its index (<c>points[3][0]</c>).</summary>
    internal sealed class PointsConverter : JsonConverter<Vector2[]>
    {
        public override bool HandleNull => true;

        public override Vector2[] Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
        {
            if (reader.TokenType != JsonTokenType.StartArray)
                throw new ScenarioJsonException("expected an array of [x, y] points, got " + JsonToken.Describe(ref reader));
            var points = new List<Vector2>();
            while (reader.Read() && reader.TokenType != JsonTokenType.EndArray)
                points.Add(Vector2Converter.ReadVector(ref reader, "[" + points.Count.ToString(CultureInfo.InvariantCulture) + "]"));
            return points.ToArray();
        }

        public override void Write(Utf8JsonWriter writer, Vector2[] value, JsonSerializerOptions options)
        {
            writer.WriteStartArray();
            foreach (Vector2 point in value) new Vector2Converter().Write(writer, point, options);
            writer.WriteEndArray();
        }
    }
}
