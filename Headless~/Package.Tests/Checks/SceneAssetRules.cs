using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using UnityTwin;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// Checks every scene and prefab the samples ship (Samples~/**/*.unity, *.prefab) as text, the way Unity would resolve it:
    /// the file is Unity YAML (<see cref="UnityYaml"/>), every fileID is unique, every local <c>{fileID: n}</c> names a document of
    /// the file (0 = none), every <c>{fileID, guid}</c> names a guid some .meta of the package holds (or Unity's built-in
    /// resources), a GameObject's components name it back, a Transform's father lists it as a child, each MonoBehaviour's
    /// <c>m_Script</c> guid is a script's .meta, and each of its keys is a serialized field declared in that script's class
    /// (nested keys: a field declared in the package's C#). Unity fills what a file leaves out with the field's default, but
    /// silently drops what it cannot match, so a misspelt key or a stale guid would otherwise pass unseen.
    /// </summary>
    public static class SceneAssetRules
    {
        // Unity's own built-in resources (default and extra), referenced by scenes without a .meta in the project.
        static readonly HashSet<string> s_BuiltInGuids = new HashSet<string>
        {
            "0000000000000000e000000000000000", "0000000000000000f000000000000000",
        };

        /// <summary>Every problem of the scenes and prefabs under <paramref name="root"/>/Samples~, as "file:line: problem".</summary>
        public static List<string> Check(string root)
        {
            var problems = new List<string>();
            string samples = Path.Combine(root, "Samples~");
            if (!Directory.Exists(samples))
                return problems;
            Dictionary<string, string> guids = UnityYaml.MetaGuids(root);
            var sources = new Sources(root);
            var files = Directory.EnumerateFiles(samples, "*.*", SearchOption.AllDirectories)
                .Where(f => f.EndsWith(".unity", StringComparison.Ordinal) || f.EndsWith(".prefab", StringComparison.Ordinal))
                .OrderBy(f => f, StringComparer.Ordinal);
            foreach (string file in files)
                CheckFile(RepoFiles.Relative(root, file), file, guids, sources, problems);
            return problems;
        }

        /// <summary>The scenes and prefabs <see cref="Check"/> reads under <paramref name="root"/> (to guard the scan itself).</summary>
        public static List<string> Files(string root)
        {
            string samples = Path.Combine(root, "Samples~");
            if (!Directory.Exists(samples))
                return new List<string>();
            return Directory.EnumerateFiles(samples, "*.*", SearchOption.AllDirectories)
                .Where(f => f.EndsWith(".unity", StringComparison.Ordinal) || f.EndsWith(".prefab", StringComparison.Ordinal))
                .Select(f => RepoFiles.Relative(root, f)).OrderBy(f => f, StringComparer.Ordinal).ToList();
        }

        static void CheckFile(string rel, string file, Dictionary<string, string> guids, Sources sources, List<string> problems)
        {
            List<UnityYaml.Document> documents;
            try
            {
                documents = UnityYaml.ParseFile(file);
            }
            catch (InvalidDataException e)
            {
                problems.Add(rel + ": " + e.Message);
                return;
            }
            var byId = new Dictionary<long, UnityYaml.Document>();
            foreach (UnityYaml.Document d in documents)
            {
                if (byId.ContainsKey(d.FileId))
                    problems.Add(rel + ":" + d.Line + ": fileID " + d.FileId + " is also used at line " + byId[d.FileId].Line);
                else
                    byId.Add(d.FileId, d);
            }
            foreach (UnityYaml.Document d in documents)
            {
                foreach (var r in UnityYaml.References(d.Body))
                {
                    if (r.Guid == null && r.FileId != 0 && !byId.ContainsKey(r.FileId))
                        problems.Add(rel + ":" + r.Line + ": fileID " + r.FileId + " names no document of this file");
                    else if (r.Guid != null && !guids.ContainsKey(r.Guid) && !s_BuiltInGuids.Contains(r.Guid))
                        problems.Add(rel + ":" + r.Line + ": guid " + r.Guid + " is in no .meta of the package");
                }
                if (d.ClassId == 1)
                    CheckComponents(rel, d, byId, problems);
                else if (d.ClassId == 4)
                    CheckHierarchy(rel, d, byId, problems);
                else if (d.ClassId == 114)
                    CheckMonoBehaviour(rel, d, guids, sources, problems);
            }
        }

        static long Id(UnityYaml.Node node) =>
            long.TryParse((node as UnityYaml.Map)?.Text("fileID"), out long id) ? id : long.MinValue;

        static void CheckComponents(string rel, UnityYaml.Document go, Dictionary<long, UnityYaml.Document> byId, List<string> problems)
        {
            if (!(go.Body["m_Component"] is UnityYaml.Sequence components) || components.Items.Count == 0)
            {
                problems.Add(rel + ":" + go.Line + ": a GameObject needs an m_Component list starting with its Transform");
                return;
            }
            for (int i = 0; i < components.Items.Count; i++)
            {
                long id = Id((components.Items[i] as UnityYaml.Map)?["component"]);
                if (!byId.TryGetValue(id, out UnityYaml.Document c))
                    continue; // reported as an unresolved reference
                if (i == 0 && c.ClassId != 4)
                    problems.Add(rel + ":" + go.Line + ": a GameObject's first component must be its Transform");
                if (Id(c.Body["m_GameObject"]) != go.FileId)
                    problems.Add(rel + ":" + c.Line + ": " + c.TypeName + " " + id + " is listed by GameObject " + go.FileId + " but names another in m_GameObject");
            }
        }

        static void CheckHierarchy(string rel, UnityYaml.Document t, Dictionary<long, UnityYaml.Document> byId, List<string> problems)
        {
            long father = Id(t.Body["m_Father"]);
            if (father != 0 && byId.TryGetValue(father, out UnityYaml.Document f)
                && !(f.Body["m_Children"] is UnityYaml.Sequence list && list.Items.Any(n => Id(n) == t.FileId)))
                problems.Add(rel + ":" + t.Line + ": Transform " + t.FileId + "'s m_Father " + father + " does not list it in m_Children");
            if (t.Body["m_Children"] is UnityYaml.Sequence children)
            {
                foreach (UnityYaml.Node child in children.Items)
                {
                    if (byId.TryGetValue(Id(child), out UnityYaml.Document c) && Id(c.Body["m_Father"]) != t.FileId)
                        problems.Add(rel + ":" + c.Line + ": Transform " + c.FileId + " is a child of " + t.FileId + " but names another m_Father");
                }
            }
        }

        static void CheckMonoBehaviour(string rel, UnityYaml.Document d, Dictionary<string, string> guids, Sources sources, List<string> problems)
        {
            string guid = (d.Body["m_Script"] as UnityYaml.Map)?.Text("guid");
            if (guid == null || !guids.TryGetValue(guid, out string script) || !script.EndsWith(".cs", StringComparison.Ordinal))
            {
                problems.Add(rel + ":" + d.Line + ": MonoBehaviour " + d.FileId + "'s m_Script guid " + guid + " is not a script's .meta in the package");
                return;
            }
            string type = Path.GetFileNameWithoutExtension(script);
            string classText = sources.Class(type);
            if (classText == null)
            {
                problems.Add(rel + ":" + d.Line + ": no class " + type + " in the package's C# (Unity needs the file name to be the class name)");
                return;
            }
            foreach (KeyValuePair<string, UnityYaml.Node> e in d.Body.Entries)
            {
                if (UnityYaml.IsMonoBehaviourHeader(e.Key))
                    continue;
                if (!Sources.DeclaresField(classText, e.Key))
                    problems.Add(rel + ":" + e.Value.Line + ": " + e.Key + " is not a field of " + type);
                else if (e.Value is UnityYaml.Map nested && nested["fileID"] == null && !IsUnityValue(nested))
                    CheckNested(rel, type + "." + e.Key, nested, sources, problems);
            }
        }

        static void CheckNested(string rel, string path, UnityYaml.Map map, Sources sources, List<string> problems)
        {
            foreach (KeyValuePair<string, UnityYaml.Node> e in map.Entries)
            {
                if (!Sources.DeclaresField(sources.All, e.Key))
                    problems.Add(rel + ":" + e.Value.Line + ": " + path + "." + e.Key + " is not a field declared in the package");
                else if (e.Value is UnityYaml.Map nested && nested["fileID"] == null && !IsUnityValue(nested))
                    CheckNested(rel, path + "." + e.Key, nested, sources, problems);
            }
        }

        // Values of Unity's own serializable types, written as Unity writes them, hold Unity's keys, not the package's fields:
        // vectors {x, y[, z[, w]]}, colours {r, g, b, a} and a LayerMask {serializedVersion: 2, m_Bits}.
        static bool IsUnityValue(UnityYaml.Map map)
        {
            var keys = new HashSet<string>(StringComparer.Ordinal);
            foreach (KeyValuePair<string, UnityYaml.Node> e in map.Entries)
                keys.Add(e.Key);
            return keys.SetEquals(new[] { "serializedVersion", "m_Bits" })
                || keys.SetEquals(new[] { "x", "y" }) || keys.SetEquals(new[] { "x", "y", "z" }) || keys.SetEquals(new[] { "x", "y", "z", "w" })
                || keys.SetEquals(new[] { "r", "g", "b", "a" });
        }

        // The package's C# (Runtime, Samples~), comments and literals stripped, and each class's text (all its partial files).
        sealed class Sources
        {
            readonly Dictionary<string, string> m_Classes = new Dictionary<string, string>(StringComparer.Ordinal);
            static readonly Regex s_Class = new Regex(@"\bclass\s+(\w+)");

            public Sources(string root)
            {
                var all = new System.Text.StringBuilder();
                foreach (string folder in new[] { "Runtime", "Samples~" })
                {
                    string dir = Path.Combine(root, folder);
                    if (!Directory.Exists(dir))
                        continue;
                    foreach (string file in Directory.EnumerateFiles(dir, "*.cs", SearchOption.AllDirectories).OrderBy(f => f, StringComparer.Ordinal))
                    {
                        string code = CSharpText.StripCommentsAndLiterals(File.ReadAllText(file));
                        all.Append(code).Append('\n');
                        foreach (Match m in s_Class.Matches(code))
                        {
                            string name = m.Groups[1].Value;
                            m_Classes[name] = m_Classes.TryGetValue(name, out string text) ? text + "\n" + code : code;
                        }
                    }
                }
                All = all.ToString();
            }

            public string All { get; }

            public string Class(string name) => m_Classes.TryGetValue(name, out string text) ? text : null;

            // A field declaration: a type, the name, then '=' (initializer), ';' or ',' (several declarators), not a method or property.
            public static bool DeclaresField(string code, string name) =>
                Regex.IsMatch(code, @"[\w>\]?]\s+" + Regex.Escape(name) + @"\s*(=(?!>)|;|,)");
        }
    }
}
