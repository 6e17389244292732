using System;
using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// Checks Unity .meta files. Unity ignores any asset without a committed .meta in a git-URL or
    /// registry package (the package is immutable), so every file and folder it imports needs one:
    /// every visible entry at the root and below its visible folders, and everything inside
    /// Samples~/&lt;sample&gt;/ (copied into Assets with its metas on import). Visible = not starting
    /// with '.' and not ending with '~'. Each meta holds one lowercase 32-hex GUID, unique in the
    /// package, and no meta may outlive its asset. Untracked files git ignores are skipped (<see cref="GitIgnored"/>): a clone
    /// never holds them. Written independently of Headless~/Tools/make-metas.py.
    /// </summary>
    public static class MetaFileRules
    {
        static readonly Regex s_Guid = new Regex("^guid: ([0-9a-f]{32})\\s*$", RegexOptions.Multiline);
        static readonly Regex s_Format = new Regex("^fileFormatVersion: 2\\s*$", RegexOptions.Multiline);
        static readonly Regex s_Folder = new Regex("^folderAsset: yes\\s*$", RegexOptions.Multiline);

        /// <summary>Every problem with the metas of the package at <paramref name="root"/>; empty when all are right.</summary>
        public static List<string> Check(string root)
        {
            var problems = new List<string>();
            GitIgnored ignored = GitIgnored.In(root);
            var imported = ImportedAssets(root, ignored);
            var guids = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (string asset in imported)
            {
                string meta = Path.Combine(root, asset + ".meta");
                if (!File.Exists(meta))
                {
                    problems.Add(asset + ": missing " + asset + ".meta");
                    continue;
                }
                string text = File.ReadAllText(meta);
                if (!s_Format.IsMatch(text))
                    problems.Add(asset + ".meta: no \"fileFormatVersion: 2\" line");
                MatchCollection found = s_Guid.Matches(text);
                if (found.Count != 1)
                {
                    problems.Add(asset + ".meta: needs exactly one \"guid: <32 lowercase hex>\" line");
                    continue;
                }
                string guid = found[0].Groups[1].Value;
                if (guids.ContainsKey(guid))
                    problems.Add(asset + ".meta: guid " + guid + " is also used by " + guids[guid] + ".meta");
                else
                    guids.Add(guid, asset);
                bool isFolder = Directory.Exists(Path.Combine(root, asset));
                if (isFolder != s_Folder.IsMatch(text))
                    problems.Add(asset + ".meta: folderAsset must be " + (isFolder ? "\"yes\" for a folder" : "absent for a file"));
            }
            var wanted = new HashSet<string>(imported, StringComparer.Ordinal);
            foreach (string meta in CandidateMetas(root))
            {
                if (ignored.Contains(meta))
                    continue;
                string asset = meta.Substring(0, meta.Length - ".meta".Length);
                string full = Path.Combine(root, asset);
                if (wanted.Contains(asset) || IsSampleFolder(asset, full))
                    continue;
                if (File.Exists(full) || Directory.Exists(full))
                    problems.Add(meta + ": meta for " + asset + ", which Unity does not import");
                else
                    problems.Add(meta + ": orphan meta, " + asset + " does not exist");
            }
            return problems;
        }

        /// <summary>Every path (relative, '/'-separated, sorted) that Unity imports from the package at <paramref name="root"/>.</summary>
        public static List<string> ImportedAssets(string root) => ImportedAssets(root, GitIgnored.In(root));

        static List<string> ImportedAssets(string root, GitIgnored ignored)
        {
            var result = new List<string>();
            foreach (string entry in Entries(root))
            {
                string name = Path.GetFileName(entry);
                if (RepoFiles.IsHidden(name) || name.EndsWith(".meta", StringComparison.Ordinal) || ignored.Contains(name))
                    continue;
                result.Add(name);
                if (Directory.Exists(entry))
                    AddVisibleBelow(root, entry, result, ignored);
            }
            string samples = Path.Combine(root, "Samples~");
            if (Directory.Exists(samples))
            {
                foreach (string sample in Entries(samples))
                {
                    if (Directory.Exists(sample) && !RepoFiles.IsHidden(Path.GetFileName(sample)))
                        AddVisibleBelow(root, sample, result, ignored);
                }
            }
            result.Sort(StringComparer.Ordinal);
            return result;
        }

        static void AddVisibleBelow(string root, string dir, List<string> result, GitIgnored ignored)
        {
            foreach (string entry in Entries(dir))
            {
                string name = Path.GetFileName(entry);
                string relative = RepoFiles.Relative(root, entry);
                if (RepoFiles.IsHidden(name) || name.EndsWith(".meta", StringComparison.Ordinal) || ignored.Contains(relative))
                    continue;
                result.Add(relative);
                if (Directory.Exists(entry))
                    AddVisibleBelow(root, entry, result, ignored);
            }
        }

        // Metas at the root, anywhere below a visible root folder, and anywhere in Samples~.
        static List<string> CandidateMetas(string root)
        {
            var metas = new List<string>();
            foreach (string entry in Entries(root))
            {
                string name = Path.GetFileName(entry);
                if (name.EndsWith(".meta", StringComparison.Ordinal) && File.Exists(entry))
                    metas.Add(name);
                else if (Directory.Exists(entry) && (!RepoFiles.IsHidden(name) || name == "Samples~"))
                {
                    foreach (string meta in Directory.EnumerateFiles(entry, "*.meta", SearchOption.AllDirectories))
                        metas.Add(RepoFiles.Relative(root, meta));
                }
            }
            metas.Sort(StringComparer.Ordinal);
            return metas;
        }

        // Samples~/<sample> itself is never imported (Unity creates the target folder), so its meta is optional.
        static bool IsSampleFolder(string asset, string full)
        {
            return asset.StartsWith("Samples~/", StringComparison.Ordinal) && asset.IndexOf('/', "Samples~/".Length) < 0 && Directory.Exists(full);
        }

        static List<string> Entries(string dir)
        {
            var entries = new List<string>(Directory.EnumerateFileSystemEntries(dir));
            entries.Sort(StringComparer.Ordinal);
            return entries;
        }
    }
}
