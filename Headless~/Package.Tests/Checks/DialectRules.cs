using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// The one C# dialect of everything Unity compiles (Runtime, Editor, Samples~), where .editorconfig cannot say it:
    /// members are private without the keyword (only an accessor may narrow itself, <c>private set</c>), while types keep
    /// an explicit <c>internal</c>, a pairing no IDE0040 option expresses; and the core computes with <c>System.Math</c>,
    /// not <c>MathF</c> (one function set for its float and double code).
    /// </summary>
    public static class DialectRules
    {
        static readonly Regex s_Private = new Regex(@"\bprivate\b(?!\s+(set|get|init)\b)");
        static readonly Regex s_MathF = new Regex(@"\bMathF\.");

        /// <summary>Every breach as "path:line: what", in path order.</summary>
        /// <param name="root">The package root.</param>
        /// <returns>The problems; empty when the dialect holds.</returns>
        public static List<string> Check(string root)
        {
            var problems = new List<string>();
            foreach (string folder in new[] { "Runtime", "Editor", "Samples~" })
            {
                string dir = Path.Combine(root, folder);
                if (!Directory.Exists(dir))
                    continue;
                var files = new List<string>(Directory.GetFiles(dir, "*.cs", SearchOption.AllDirectories));
                files.Sort(System.StringComparer.Ordinal);
                foreach (string file in files)
                    CheckFile(root, file, folder == "Runtime", problems);
            }
            return problems;
        }

        static void CheckFile(string root, string file, bool runtime, List<string> problems)
        {
            string[] lines = CSharpText.StripCommentsAndLiterals(File.ReadAllText(file)).Split('\n');
            string rel = RepoFiles.Relative(root, file);
            for (int i = 0; i < lines.Length; i++)
            {
                if (s_Private.IsMatch(lines[i]))
                    problems.Add(rel + ":" + (i + 1) + ": explicit `private` (members are private by default here)");
                if (runtime && s_MathF.IsMatch(lines[i]))
                    problems.Add(rel + ":" + (i + 1) + ": `MathF` (the runtime uses System.Math)");
            }
        }
    }
}
