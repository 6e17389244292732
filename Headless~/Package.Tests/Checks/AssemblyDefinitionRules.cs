using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// Checks every .asmdef under Runtime/, Editor/, Tests/ and Samples~/ as Unity's
    /// CustomScriptAssemblyData would read it, plus the package's own assembly rules (STYLE.md).
    /// </summary>
    public static class AssemblyDefinitionRules
    {
        /// <summary>Name of the engine-free core assembly, which must set noEngineReferences.</summary>
        public const string CoreAssembly = "Touchdown.Core";

        /// <summary>
        /// Assemblies outside this repository that package asmdefs may reference by name. Extend
        /// deliberately: every entry is a dependency a user must have (or a Unity built-in).
        /// </summary>
        public static readonly string[] KnownExternalAssemblies =
        {
            "UnityEngine.TestRunner",
            "UnityEditor.TestRunner",
            "Unity.2D.IK.Runtime",
            "Unity.InputSystem",
        };

        static readonly string[] s_Folders = { "Runtime", "Editor", "Tests", "Samples~" };

        /// <summary>Every problem found in the asmdefs below <paramref name="root"/>; empty when all are valid.</summary>
        public static List<string> Check(string root)
        {
            var problems = new List<string>();
            var defs = Load(root, problems);
            var owners = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (KeyValuePair<string, JsonElement> d in defs)
            {
                string name = RepoFiles.GetString(d.Value, "name");
                if (string.IsNullOrWhiteSpace(name))
                    problems.Add(d.Key + ": name is missing or empty");
                else if (owners.ContainsKey(name))
                    problems.Add(d.Key + ": name " + name + " is also used by " + owners[name]);
                else
                    owners.Add(name, d.Key);
            }
            var known = new HashSet<string>(owners.Keys, StringComparer.Ordinal);
            known.UnionWith(KnownExternalAssemblies);
            foreach (KeyValuePair<string, JsonElement> d in defs)
                CheckOne(d.Key, d.Value, known, problems);
            CheckCore(defs, problems);
            CheckSamplesHaveAssemblies(root, problems);
            return problems;
        }

        static List<KeyValuePair<string, JsonElement>> Load(string root, List<string> problems)
        {
            var defs = new List<KeyValuePair<string, JsonElement>>();
            foreach (string folder in s_Folders)
            {
                string dir = Path.Combine(root, folder);
                if (!Directory.Exists(dir))
                    continue;
                var files = new List<string>(Directory.EnumerateFiles(dir, "*.asmdef", SearchOption.AllDirectories));
                files.Sort(StringComparer.Ordinal);
                foreach (string file in files)
                {
                    using (JsonDocument doc = RepoFiles.ReadJson(root, file, problems))
                    {
                        if (doc == null)
                            continue;
                        if (doc.RootElement.ValueKind != JsonValueKind.Object)
                            problems.Add(RepoFiles.Relative(root, file) + ": the root must be an object");
                        else
                            defs.Add(new KeyValuePair<string, JsonElement>(RepoFiles.Relative(root, file), doc.RootElement.Clone()));
                    }
                }
            }
            return defs;
        }

        static void CheckOne(string rel, JsonElement d, HashSet<string> known, List<string> problems)
        {
            if (string.IsNullOrWhiteSpace(RepoFiles.GetString(d, "rootNamespace")))
                problems.Add(rel + ": rootNamespace is missing or empty");
            foreach (string reference in RepoFiles.GetStrings(d, "references", rel, problems))
            {
                if (reference.StartsWith("GUID:", StringComparison.OrdinalIgnoreCase))
                    problems.Add(rel + ": reference " + reference + " uses a GUID; reference assemblies by name");
                else if (!known.Contains(reference))
                    problems.Add(rel + ": reference " + reference + " is neither an asmdef in this package nor a known Unity assembly");
            }
            List<string> include = RepoFiles.GetStrings(d, "includePlatforms", rel, problems);
            List<string> exclude = RepoFiles.GetStrings(d, "excludePlatforms", rel, problems);
            if (include.Count > 0 && exclude.Count > 0)
                problems.Add(rel + ": sets both includePlatforms and excludePlatforms, which Unity rejects");
            if (rel.StartsWith("Editor/", StringComparison.Ordinal) && (include.Count != 1 || include[0] != "Editor"))
                problems.Add(rel + ": an Editor assembly needs includePlatforms [\"Editor\"]");
            // The package's tests, and a sample's own tests (Samples~/<sample>/Tests/), which Unity compiles once the sample is imported.
            if (rel.StartsWith("Tests/", StringComparison.Ordinal) || (rel.StartsWith("Samples~/", StringComparison.Ordinal) && rel.Contains("/Tests/")))
                CheckTestAssembly(rel, d, problems);
        }

        // Test assemblies stay out of player builds and out of users' projects unless tests are enabled.
        static void CheckTestAssembly(string rel, JsonElement d, List<string> problems)
        {
            if (!RepoFiles.GetStrings(d, "defineConstraints", rel, problems).Contains("UNITY_INCLUDE_TESTS"))
                problems.Add(rel + ": a test assembly needs defineConstraints [\"UNITY_INCLUDE_TESTS\"]");
            if (!RepoFiles.GetBool(d, "overrideReferences", false) || !RepoFiles.GetStrings(d, "precompiledReferences", rel, problems).Contains("nunit.framework.dll"))
                problems.Add(rel + ": a test assembly needs overrideReferences true and precompiledReferences [\"nunit.framework.dll\"]");
            if (RepoFiles.GetBool(d, "autoReferenced", true))
                problems.Add(rel + ": a test assembly needs autoReferenced false (Unity's default is true)");
        }

        static void CheckCore(List<KeyValuePair<string, JsonElement>> defs, List<string> problems)
        {
            foreach (KeyValuePair<string, JsonElement> d in defs)
            {
                if (RepoFiles.GetString(d.Value, "name") != CoreAssembly)
                    continue;
                if (!d.Key.StartsWith("Runtime/Core/", StringComparison.Ordinal) || d.Key.IndexOf('/', "Runtime/Core/".Length) >= 0)
                    problems.Add(d.Key + ": " + CoreAssembly + " must sit directly in Runtime/Core");
                if (!RepoFiles.GetBool(d.Value, "noEngineReferences", false))
                    problems.Add(d.Key + ": " + CoreAssembly + " needs noEngineReferences true");
                return;
            }
            problems.Add("Runtime/Core: no asmdef named " + CoreAssembly);
        }

        static void CheckSamplesHaveAssemblies(string root, List<string> problems)
        {
            string samples = Path.Combine(root, "Samples~");
            if (!Directory.Exists(samples))
                return;
            foreach (string sample in Directory.EnumerateDirectories(samples))
            {
                bool hasCode = Directory.EnumerateFiles(sample, "*.cs", SearchOption.AllDirectories).Any();
                bool hasAsmdef = Directory.EnumerateFiles(sample, "*.asmdef", SearchOption.AllDirectories).Any();
                if (hasCode && !hasAsmdef)
                    problems.Add(RepoFiles.Relative(root, sample) + ": sample code needs its own asmdef");
            }
        }
    }
}
