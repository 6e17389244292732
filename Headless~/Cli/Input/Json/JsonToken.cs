using System.Buffers;
using System;
using System.Text;
using System.Text.Json;

namespace Touchdown.Cli
{
    /// <summary>Words for JSON values in "expected ..., got ..." messages, from a reader's current token or a parsed element.</summary>
    internal static class JsonToken
    {
        /// <summary>What the reader's current token is: <c>an object</c>, <c>a string "fast"</c>, <c>the number 5</c>, <c>null</c>...</summary>
        public static string Describe(ref Utf8JsonReader reader)
        {
            switch (reader.TokenType)
            {
                case JsonTokenType.StartObject: return "an object";
                case JsonTokenType.StartArray: return "an array";
                case JsonTokenType.String: return "a string " + Shorten("\"" + Raw(ref reader) + "\"");
                case JsonTokenType.Number: return "the number " + Raw(ref reader);
                case JsonTokenType.True: return "true";
                case JsonTokenType.False: return "false";
                default: return "null";
            }
        }

        /// <summary>What <paramref name="value"/> is, in the words of <see cref="Describe(ref Utf8JsonReader)"/>.</summary>
        public static string Describe(JsonElement value)
        {
            switch (value.ValueKind)
            {
                case JsonValueKind.Object: return "an object";
                case JsonValueKind.Array: return "an array";
                case JsonValueKind.String: return "a string " + Shorten(value.GetRawText());
                case JsonValueKind.Number: return "the number " + value.GetRawText();
                case JsonValueKind.True: return "true";
                case JsonValueKind.False: return "false";
                default: return "null";
            }
        }

        /// <summary>The token's text as written in the file (a number's digits, a string's escaped content).</summary>
        public static string Raw(ref Utf8JsonReader reader)
        {
            ReadOnlySpan<byte> span = reader.HasValueSequence ? reader.ValueSequence.ToArray() : reader.ValueSpan;
            return Encoding.UTF8.GetString(span);
        }

        static string Shorten(string quoted) => quoted.Length <= 40 ? quoted : quoted.Substring(0, 37) + "...\"";
    }
}
