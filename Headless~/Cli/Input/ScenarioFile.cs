using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using System.Text.Json;

namespace Touchdown.Cli
{
    /// <summary>
    /// A scenario file (format: Documentation~/scenario-format.md), opened and checked as a whole: its text (UTF-8, with or
    /// without a byte-order mark, or UTF-16/32 with one), its JSON syntax and its root object. The scenarios are then read one
    /// at a time (<see cref="Entries"/>), so memory holds the file's bytes and one scenario, whatever the file's length.
    /// </summary>
    internal sealed class ScenarioFile
    {
        /// <summary>Deepest nesting read (System.Text.Json's default); a scenario file needs 5 levels.</summary>
        public const int MaxDepth = 64;

        /// <summary>Largest file read, bytes (256 MiB).</summary>
        public const long MaxBytes = 256L << 20;

        static readonly string[] s_RootFields = { "$schema", "description", "scenarios" };

        readonly byte[] m_Utf8;
        readonly List<(int Start, int Length)> m_Items;

        ScenarioFile(byte[] utf8, string source)
        {
            Source = source;
            m_Utf8 = utf8;
            m_Items = ReadRoot(utf8, source);
        }

        /// <summary>What messages and output call the file: its path, "(standard input)" or the built-in scene's name.</summary>
        public string Source { get; }

        /// <summary>How many scenarios the file holds.</summary>
        public int Count => m_Items.Count;

        /// <summary>Opens a file given as text (the built-in scenes, tests).</summary>
        public static ScenarioFile FromText(string json, string source) => new ScenarioFile(Encoding.UTF8.GetBytes(json), source);

        /// <summary>Opens the bytes of a file or of standard input.</summary>
        public static ScenarioFile FromBytes(byte[] bytes, string source) => new ScenarioFile(TextEncoding.ToUtf8(bytes, source), source);

        /// <summary>Each scenario in turn, parsed only when reached; a bad one is an entry with an error, not an exception.</summary>
        public IEnumerable<ScenarioEntry> Entries()
        {
            var options = new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip, MaxDepth = MaxDepth };
            for (int i = 0; i < m_Items.Count; i++)
            {
                if (m_Utf8[m_Items[i].Start] != (byte)'{')
                {
                    yield return ScenarioReader.NotAnObject(i, Describe(m_Items[i].Start, m_Items[i].Length));
                    continue;
                }
                using (JsonDocument document = JsonDocument.Parse(m_Utf8.AsMemory(m_Items[i].Start, m_Items[i].Length), options))
                    yield return ScenarioReader.Read(document.RootElement, i);
            }
        }

        /// <summary>What the JSON value at these bytes is, in the words of <see cref="JsonToken.Describe(ref Utf8JsonReader)"/>.</summary>
        string Describe(int start, int length)
        {
            var reader = new Utf8JsonReader(m_Utf8.AsSpan(start, length), new JsonReaderOptions { CommentHandling = JsonCommentHandling.Skip, MaxDepth = MaxDepth });
            reader.Read();
            return JsonToken.Describe(ref reader);
        }

        /// <summary>Checks the syntax and the root object; returns where each element of <c>scenarios</c> lies in the bytes.</summary>
        static List<(int, int)> ReadRoot(byte[] utf8, string source)
        {
            JsonSyntax.Check(utf8, source);
            var reader = new Utf8JsonReader(utf8, new JsonReaderOptions { CommentHandling = JsonCommentHandling.Skip, MaxDepth = MaxDepth });
            reader.Read();
            if (reader.TokenType != JsonTokenType.StartObject)
                throw new InputException(source, "expected a scenario file {\"scenarios\": [...]}, got " + JsonToken.Describe(ref reader));
            List<(int, int)> items = null;
            var seen = new HashSet<string>(StringComparer.Ordinal);
            while (reader.Read() && reader.TokenType == JsonTokenType.PropertyName)
            {
                string name = FieldName(ref reader, source);
                string at = source + ": " + name;
                if (Array.IndexOf(s_RootFields, name) < 0)
                    throw new InputException(at, "unknown field (expected one of: " + string.Join(", ", s_RootFields) + ")");
                if (!seen.Add(name))
                    throw new InputException(at, "duplicate field");
                reader.Read();
                if (name != "scenarios")
                {
                    if (reader.TokenType != JsonTokenType.String)
                        throw new InputException(at, "expected a string, got " + JsonToken.Describe(ref reader));
                    reader.Skip();
                    continue;
                }
                if (reader.TokenType != JsonTokenType.StartArray)
                    throw new InputException(at, "expected an array of scenarios, got " + JsonToken.Describe(ref reader));
                items = new List<(int, int)>();
                while (reader.Read() && reader.TokenType != JsonTokenType.EndArray)
                {
                    int start = (int)reader.TokenStartIndex;
                    reader.Skip();
                    items.Add((start, (int)reader.BytesConsumed - start));
                }
                if (items.Count == 0)
                    throw new InputException(at, "expected at least one scenario, got an empty array");
            }
            if (items == null)
                throw new InputException(source + ": scenarios", "missing required field");
            return items;
        }

        static string FieldName(ref Utf8JsonReader reader, string source)
        {
            try
            {
                return reader.GetString();
            }
            catch (InvalidOperationException)
            {
                throw new InputException(source, "a field name is not valid text (an unpaired surrogate escape such as \\ud800)");
            }
        }
    }
}
