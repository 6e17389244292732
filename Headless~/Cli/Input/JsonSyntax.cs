using System;
using System.Text.Json;

namespace Touchdown.Cli
{
    /// <summary>
    /// Checks that a file is well-formed JSON (comments allowed, trailing commas not) before anything is read from it, and says
    /// what is wrong in plain words with the line and column: an empty file, JSON that ends early, a trailing comma.
    /// </summary>
    internal static class JsonSyntax
    {
        /// <summary>Throws an <see cref="InputException"/> at <paramref name="source"/> when <paramref name="utf8"/> is not one JSON value.</summary>
        public static void Check(ReadOnlySpan<byte> utf8, string source)
        {
            JsonException error = FirstError(utf8, allowTrailingCommas: false);
            if (error == null) return;
            int line = (int)(error.LineNumber ?? 0), column = (int)(error.BytePositionInLine ?? 0);
            if (IsBlank(utf8))
                throw new InputException(source, "the file is empty (a scenario file is {\"scenarios\": [...]})");
            if (error.Message.Contains("does not contain any JSON tokens", StringComparison.Ordinal))
                throw new InputException(source, "the file holds no JSON value, only comments");
            string where = "malformed JSON at line " + (line + 1) + ", column " + (column + 1) + ": ";
            JsonException lenient = FirstError(utf8, allowTrailingCommas: true);
            if (lenient == null || lenient.LineNumber != error.LineNumber || lenient.BytePositionInLine != error.BytePositionInLine)
                throw new InputException(source, where + "a comma before a closing } or ] (JSON allows no trailing comma)");
            if (Offset(utf8, line, column) > LastNonBlank(utf8))
                throw new InputException(source, where + "the JSON ends before it is complete (an object, array or string is not closed)");
            if (error.Message.Contains("maximum configured depth", StringComparison.Ordinal))
                throw new InputException(source, where + "nested more than " + ScenarioFile.MaxDepth + " levels deep");
            throw new InputException(source, where + Plain(error.Message));
        }

        static JsonException FirstError(ReadOnlySpan<byte> utf8, bool allowTrailingCommas)
        {
            var options = new JsonReaderOptions
            {
                CommentHandling = JsonCommentHandling.Skip,
                AllowTrailingCommas = allowTrailingCommas,
                MaxDepth = ScenarioFile.MaxDepth,
            };
            var reader = new Utf8JsonReader(utf8, options);
            try
            {
                while (reader.Read()) { }
                return null;
            }
            catch (JsonException e)
            {
                return e;
            }
        }

        /// <summary>System.Text.Json's sentence without its position tail (the message already has line and column).</summary>
        static string Plain(string message)
        {
            int cut = message.IndexOf(" LineNumber:", StringComparison.Ordinal);
            string text = (cut > 0 ? message.Substring(0, cut) : message).Trim();
            return InputException.OneLine(text.TrimEnd('.'));
        }

        static bool IsBlank(ReadOnlySpan<byte> utf8) => LastNonBlank(utf8) < 0;

        static int LastNonBlank(ReadOnlySpan<byte> utf8)
        {
            for (int i = utf8.Length - 1; i >= 0; i--)
                if (utf8[i] != ' ' && utf8[i] != '\t' && utf8[i] != '\r' && utf8[i] != '\n') return i;
            return -1;
        }

        /// <summary>The byte offset of a reader position (0-based line, byte in line).</summary>
        static int Offset(ReadOnlySpan<byte> utf8, int line, int column)
        {
            int offset = 0;
            for (int l = 0; l < line && offset < utf8.Length; offset++)
                if (utf8[offset] == '\n') l++;
            return offset + column;
        }
    }
}
