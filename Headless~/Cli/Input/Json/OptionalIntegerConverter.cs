using System;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>An optional whole number: absent is null, but an explicit <c>null</c> is rejected (leave the field out instead).</summary>
    internal sealed class OptionalIntegerConverter : JsonConverter<int?>
    {
        static readonly IntegerConverter s_Integer = new IntegerConverter();

        public override bool HandleNull => true;

        public override int? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) =>
            s_Integer.Read(ref reader, typeof(int), options);

        public override void Write(Utf8JsonWriter writer, int? value, JsonSerializerOptions options) => writer.WriteNumberValue(value.Value);
    }
}
