using System;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>An optional float: absent is null, but an explicit <c>null</c> is rejected (leave the field out instead).</summary>
    internal sealed class OptionalFloatConverter : JsonConverter<float?>
    {
        public override bool HandleNull => true;

        public override float? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) => FloatConverter.ReadFloat(ref reader, "");

        public override void Write(Utf8JsonWriter writer, float? value, JsonSerializerOptions options) => writer.WriteNumberValue(value.Value);
    }
}
