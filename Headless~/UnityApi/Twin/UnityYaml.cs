using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;

namespace UnityTwin
{
    /// <summary>
    /// Reads the YAML subset Unity writes for scenes, prefabs and native assets (<c>%YAML 1.1</c>, <c>%TAG !u! tag:unity3d.com,2011:</c>,
    /// then documents <c>--- !u!&lt;classID&gt; &amp;&lt;fileID&gt;</c>, each one root key naming the class over a block map): block maps
    /// indented by two, sequences written at their key's indent (<c>- item</c>), flow maps (<c>{fileID: 0}</c>, <c>{x: 0, y: 1}</c>),
    /// the empty flow list <c>[]</c> and plain scalars (keys may hold spaces: <c>near clip plane: 0.3</c>). Anything else (quoted or
    /// multi-line scalars, anchors inside a document, <c>stripped</c> prefab documents) is reported as an
    /// <see cref="InvalidDataException"/> naming the line, never read wrongly. Shared by the scene loader and the package's scene checks.
    /// </summary>
    public static class UnityYaml
    {
        /// <summary>One <c>--- !u!classID &amp;fileID</c> document.</summary>
        public sealed class Document
        {
            /// <summary>Unity's class ID (1 GameObject, 4 Transform, 114 MonoBehaviour ...).</summary>
            public int ClassId;

            /// <summary>The document's local file ID, unique within the file.</summary>
            public long FileId;

            /// <summary>The class name written as the document's root key.</summary>
            public string TypeName;

            /// <summary>The root key's map (the object's serialized fields).</summary>
            public Map Body;

            /// <summary>1-based line of the document's header.</summary>
            public int Line;
        }

        /// <summary>A node of a document: a <see cref="Scalar"/>, a <see cref="Map"/> or a <see cref="Sequence"/>.</summary>
        public abstract class Node
        {
            /// <summary>1-based line the node starts on.</summary>
            public int Line;
        }

        /// <summary>A plain scalar, as written (possibly empty).</summary>
        public sealed class Scalar : Node
        {
            /// <summary>The text.</summary>
            public string Value;

            /// <summary>The text as a float (invariant culture); NaN when it is not a number.</summary>
            public float AsFloat => float.TryParse(Value, NumberStyles.Float, CultureInfo.InvariantCulture, out float f) ? f : float.NaN;
        }

        /// <summary>A map, keys in file order.</summary>
        public sealed class Map : Node
        {
            /// <summary>The entries in file order.</summary>
            public readonly List<KeyValuePair<string, Node>> Entries = new List<KeyValuePair<string, Node>>();

            /// <summary>The value of <paramref name="key"/>, or null.</summary>
            public Node this[string key]
            {
                get
                {
                    foreach (KeyValuePair<string, Node> e in Entries)
                    {
                        if (e.Key == key)
                            return e.Value;
                    }
                    return null;
                }
            }

            /// <summary>The scalar text of <paramref name="key"/>, or null when absent or not a scalar.</summary>
            public string Text(string key) => (this[key] as Scalar)?.Value;
        }

        /// <summary>A sequence, items in file order.</summary>
        public sealed class Sequence : Node
        {
            /// <summary>The items.</summary>
            public readonly List<Node> Items = new List<Node>();
        }

        static readonly HashSet<string> s_MonoBehaviourHeader = new HashSet<string>
        {
            "m_ObjectHideFlags", "m_CorrespondingSourceObject", "m_PrefabInstance", "m_PrefabAsset", "m_GameObject", "m_Enabled",
            "m_EditorHideFlags", "m_Script", "m_Name", "m_EditorClassIdentifier",
        };

        /// <summary>True for the keys every MonoBehaviour document carries that are Unity's, not the script's (the rest are its serialized fields).</summary>
        public static bool IsMonoBehaviourHeader(string key) => s_MonoBehaviourHeader.Contains(key);

        /// <summary>Every guid a <c>.meta</c> file under <paramref name="root"/> holds, to the path of the asset it describes.</summary>
        public static Dictionary<string, string> MetaGuids(string root)
        {
            var guids = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (string meta in Directory.EnumerateFiles(root, "*.meta", SearchOption.AllDirectories))
            {
                foreach (string line in File.ReadLines(meta))
                {
                    if (!line.StartsWith("guid: ", StringComparison.Ordinal))
                        continue;
                    guids[line.Substring(6).Trim()] = meta.Substring(0, meta.Length - ".meta".Length);
                    break;
                }
            }
            return guids;
        }

        /// <summary>Parses the file at <paramref name="path"/>.</summary>
        public static List<Document> ParseFile(string path) => Parse(File.ReadAllText(path), Path.GetFileName(path));

        /// <summary>Parses Unity YAML <paramref name="text"/>; <paramref name="source"/> names it in error messages.</summary>
        /// <exception cref="InvalidDataException">The text is outside the subset Unity writes (the message names the line).</exception>
        public static List<Document> Parse(string text, string source)
        {
            string[] lines = text.Replace("\r\n", "\n").Split('\n');
            var documents = new List<Document>();
            if (lines.Length < 2 || lines[0] != "%YAML 1.1" || lines[1] != "%TAG !u! tag:unity3d.com,2011:")
                throw new InvalidDataException(source + ": does not start with Unity's %YAML 1.1 and %TAG !u! tag:unity3d.com,2011: lines");
            int i = 2;
            while (i < lines.Length)
            {
                string line = lines[i];
                if (line.Length == 0)
                {
                    i++;
                    continue;
                }
                if (!line.StartsWith("--- !u!", StringComparison.Ordinal))
                    throw Error(source, i, "expected a document header '--- !u!<classID> &<fileID>'");
                string[] header = line.Substring("--- !u!".Length).Split(' ');
                if (header.Length != 2 || !header[1].StartsWith("&", StringComparison.Ordinal)
                    || !int.TryParse(header[0], NumberStyles.None, CultureInfo.InvariantCulture, out int classId)
                    || !long.TryParse(header[1].Substring(1), NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out long fileId))
                    throw Error(source, i, "a document header is '--- !u!<classID> &<fileID>' (stripped or tagged documents are not read)");
                var document = new Document { ClassId = classId, FileId = fileId, Line = i + 1 };
                i++;
                if (i >= lines.Length || !lines[i].EndsWith(":", StringComparison.Ordinal) || Indent(lines[i]) != 0)
                    throw Error(source, i, "a document holds one root key naming its class ('GameObject:')");
                document.TypeName = lines[i].Substring(0, lines[i].Length - 1);
                i++;
                var reader = new Reader(lines, source, i);
                document.Body = reader.Block(2) as Map ?? new Map { Line = i + 1 };
                i = reader.Position;
                documents.Add(document);
            }
            return documents;
        }

        /// <summary>Every <c>{fileID: …}</c> reference in <paramref name="node"/>: its file ID and its guid (null for a local reference).</summary>
        public static IEnumerable<(long FileId, string Guid, int Line)> References(Node node)
        {
            if (node is Map map)
            {
                if (map["fileID"] is Scalar id && long.TryParse(id.Value, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out long fileId))
                    yield return (fileId, map.Text("guid"), map.Line);
                foreach (KeyValuePair<string, Node> e in map.Entries)
                {
                    foreach (var r in References(e.Value))
                        yield return r;
                }
            }
            else if (node is Sequence sequence)
            {
                foreach (Node item in sequence.Items)
                {
                    foreach (var r in References(item))
                        yield return r;
                }
            }
        }

        static int Indent(string line)
        {
            int n = 0;
            while (n < line.Length && line[n] == ' ')
                n++;
            return n;
        }

        static InvalidDataException Error(string source, int index, string message) =>
            new InvalidDataException(source + ":" + (index + 1) + ": " + message);

        // Block structure over the lines of one document; stops at the next document header.
        sealed class Reader
        {
            readonly string[] m_Lines;
            readonly string m_Source;
            int m_Position;
            string m_Pending;      // a "- key: value" item's first entry, re-read as a map line at m_PendingIndent
            int m_PendingIndent;

            public Reader(string[] lines, string source, int position)
            {
                m_Lines = lines;
                m_Source = source;
                m_Position = position;
            }

            public int Position => m_Position;

            bool AtEnd => m_Pending == null && (m_Position >= m_Lines.Length || m_Lines[m_Position].StartsWith("---", StringComparison.Ordinal)
                || m_Lines[m_Position].Length == 0);

            int CurrentIndent => m_Pending != null ? m_PendingIndent : Indent(m_Lines[m_Position]);

            string CurrentText => m_Pending ?? m_Lines[m_Position].Substring(Indent(m_Lines[m_Position]));

            void Advance()
            {
                if (m_Pending != null)
                    m_Pending = null;
                else
                    m_Position++;
            }

            public Node Block(int indent)
            {
                if (AtEnd || CurrentIndent < indent)
                    return null;
                return CurrentText.StartsWith("- ", StringComparison.Ordinal) || CurrentText == "-" ? Items(CurrentIndent) : Entries(CurrentIndent);
            }

            Map Entries(int indent)
            {
                var map = new Map { Line = m_Position + 1 };
                while (!AtEnd && CurrentIndent == indent && !CurrentText.StartsWith("- ", StringComparison.Ordinal))
                {
                    int line = m_Position;
                    string text = CurrentText;
                    int colon = text.IndexOf(": ", StringComparison.Ordinal);
                    string key, rest;
                    if (colon >= 0)
                    {
                        key = text.Substring(0, colon);
                        rest = text.Substring(colon + 2);
                    }
                    else if (text.EndsWith(":", StringComparison.Ordinal))
                    {
                        key = text.Substring(0, text.Length - 1);
                        rest = "";
                    }
                    else
                        throw Error(m_Source, line, "expected 'key: value' (multi-line scalars are not read)");
                    Advance();
                    Node value;
                    if (rest.Length > 0)
                        value = Inline(rest, line);
                    else if (!AtEnd && (CurrentIndent > indent || (CurrentIndent == indent && CurrentText.StartsWith("- ", StringComparison.Ordinal))))
                        value = Block(CurrentIndent);
                    else
                        value = new Scalar { Value = "", Line = line + 1 };
                    map.Entries.Add(new KeyValuePair<string, Node>(key, value));
                }
                if (!AtEnd && CurrentIndent > indent)
                    throw Error(m_Source, m_Position, "unexpected indentation");
                return map;
            }

            Sequence Items(int indent)
            {
                var sequence = new Sequence { Line = m_Position + 1 };
                while (!AtEnd && CurrentIndent == indent && CurrentText.StartsWith("- ", StringComparison.Ordinal))
                {
                    int line = m_Position;
                    string item = CurrentText.Substring(2);
                    if (item.StartsWith("{", StringComparison.Ordinal) || item.StartsWith("[", StringComparison.Ordinal) || !LooksLikeEntry(item))
                    {
                        Advance();
                        sequence.Items.Add(Inline(item, line));
                        continue;
                    }
                    // "- key: value" opens a map whose further entries sit two columns in.
                    m_Position++;
                    m_Pending = item;
                    m_PendingIndent = indent + 2;
                    sequence.Items.Add(Entries(indent + 2));
                }
                return sequence;
            }

            static bool LooksLikeEntry(string text) => text.Contains(": ") || text.EndsWith(":", StringComparison.Ordinal);

            Node Inline(string text, int line)
            {
                int at = 0;
                Node node = Flow(text, ref at, line, false);
                if (at != text.Length)
                    throw Error(m_Source, line, "unexpected text after a value: '" + text.Substring(at) + "'");
                return node;
            }

            Node Flow(string text, ref int at, int line, bool nested)
            {
                if (at < text.Length && text[at] == '{')
                {
                    var map = new Map { Line = line + 1 };
                    at++;
                    SkipSpaces(text, ref at);
                    while (at < text.Length && text[at] != '}')
                    {
                        int colon = text.IndexOf(':', at);
                        if (colon < 0)
                            throw Error(m_Source, line, "a flow map entry needs 'key: value'");
                        string key = text.Substring(at, colon - at).Trim();
                        at = colon + 1;
                        SkipSpaces(text, ref at);
                        map.Entries.Add(new KeyValuePair<string, Node>(key, Flow(text, ref at, line, true)));
                        SkipSpaces(text, ref at);
                        if (at < text.Length && text[at] == ',')
                        {
                            at++;
                            SkipSpaces(text, ref at);
                        }
                    }
                    if (at >= text.Length)
                        throw Error(m_Source, line, "an unclosed flow map");
                    at++;
                    return map;
                }
                if (at < text.Length && text[at] == '[')
                {
                    if (at + 1 < text.Length && text[at + 1] == ']')
                    {
                        at += 2;
                        return new Sequence { Line = line + 1 };
                    }
                    throw Error(m_Source, line, "only the empty flow list [] is read");
                }
                if (at < text.Length && (text[at] == '"' || text[at] == '\''))
                    throw Error(m_Source, line, "quoted scalars are not read");
                var value = new StringBuilder();
                while (at < text.Length && !(nested && (text[at] == ',' || text[at] == '}')))
                    value.Append(text[at++]);
                return new Scalar { Value = value.ToString().TrimEnd(), Line = line + 1 };
            }

            static void SkipSpaces(string text, ref int at)
            {
                while (at < text.Length && text[at] == ' ')
                    at++;
            }
        }
    }
}
