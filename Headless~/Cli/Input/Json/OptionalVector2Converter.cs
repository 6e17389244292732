using System;
using System.Numerics;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>An optional <c>[x, y]</c>: absent is null, an explicit null is rejected.</summary>
    internal sealed class OptionalVector2Converter : JsonConverter<Vector2?>
    {
        public override bool HandleNull => true;

        public override Vector2? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) =>
            Vector2Converter.ReadVector(ref reader, "");

        public override void Write(Utf8JsonWriter writer, Vector2? value, JsonSerializerOptions options) =>
            new Vector2Converter().Write(writer, value.Value, options);
    }
}
