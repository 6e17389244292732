using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;
using System.Xml.Linq;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// The pictures and example outputs in the docs are what the CLI produces now. Each picture in Documentation~/images has its
    /// SVG source committed beside the PNG the docs show; the SVG is compared with what the command listed for it in
    /// Headless~/Tools/doc-pictures.txt draws now (the PNG is only checked to exist with the SVG's proportions, since PNG bytes
    /// depend on the rasteriser). Every fenced block after an <c>&lt;!-- example: ARGS --&gt;</c> line in the user docs must
    /// agree, field for field, with what <c>ARGS</c> prints now (a block may leave fields out). When one fails, run
    /// <c>python3 Headless~/Tools/regenerate-docs.py</c> and commit what it rewrites.
    /// </summary>
    public sealed class DocStalenessTests
    {
        const string k_Fix = " is stale: run python3 Headless~/Tools/regenerate-docs.py and commit the result";
        static readonly Regex s_Marker = new Regex(@"^<!-- example: (.+?) -->\s*$");

        static string Root
        {
            get
            {
                for (string dir = TestContext.CurrentContext.TestDirectory; !string.IsNullOrEmpty(dir); dir = Path.GetDirectoryName(dir))
                    if (File.Exists(Path.Combine(dir, "package.json")) && Directory.Exists(Path.Combine(dir, "Documentation~")))
                        return dir;
                throw new InvalidOperationException("no package root above " + TestContext.CurrentContext.TestDirectory);
            }
        }

        static IEnumerable<TestCaseData> Pictures()
        {
            foreach (string line in File.ReadAllLines(Path.Combine(Root, "Headless~", "Tools", "doc-pictures.txt")))
            {
                string trimmed = line.Trim();
                if (trimmed.Length == 0 || trimmed.StartsWith("#", StringComparison.Ordinal)) continue;
                string[] words = trimmed.Split(' ', StringSplitOptions.RemoveEmptyEntries);
                yield return new TestCaseData(words[0], words.Skip(1).ToArray()).SetName("Picture_" + words[0] + "_MatchesTheCli");
            }
        }

        [TestCaseSource(nameof(Pictures))]
        public void Picture(string name, string[] args)
        {
            string svgPath = Path.Combine(Root, "Documentation~", "images", name + ".svg");
            string pngPath = Path.ChangeExtension(svgPath, ".png");
            Assert.That(File.Exists(svgPath), Is.True, "Documentation~/images/" + name + ".svg is missing: run python3 Headless~/Tools/regenerate-docs.py");

            string drawn = Run(args);

            string committed = File.ReadAllText(svgPath);
            Assert.That(committed == drawn, Is.True, "Documentation~/images/" + name + ".svg" + k_Fix + FirstDifference(committed, drawn));
            Assert.That(File.Exists(pngPath), Is.True, "Documentation~/images/" + name + ".png" + k_Fix);
            XElement svg = XDocument.Parse(drawn).Root;
            double aspect = double.Parse((string)svg.Attribute("width"), System.Globalization.CultureInfo.InvariantCulture)
                / double.Parse((string)svg.Attribute("height"), System.Globalization.CultureInfo.InvariantCulture);
            (int width, int height) = PngSize(pngPath);
            Assert.That((double)width / height, Is.EqualTo(aspect).Within(0.01 * aspect), name + ".png has another layout than its SVG" + k_Fix.Replace(" is stale", ""));
        }

        static IEnumerable<TestCaseData> Examples()
        {
            var files = new List<string> { Path.Combine(Root, "README.md"), Path.Combine(Root, "CHANGELOG.md") };
            files.AddRange(Directory.GetFiles(Path.Combine(Root, "Documentation~"), "*.md").OrderBy(f => f, StringComparer.Ordinal));
            foreach (string file in files)
            {
                string[] lines = File.ReadAllLines(file);
                for (int i = 0; i + 1 < lines.Length; i++)
                {
                    Match m = s_Marker.Match(lines[i]);
                    if (!m.Success || !lines[i + 1].StartsWith("```", StringComparison.Ordinal)) continue;
                    int end = i + 2;
                    while (end < lines.Length && !lines[end].StartsWith("```", StringComparison.Ordinal)) end++;
                    string quoted = string.Join("\n", lines.Skip(i + 2).Take(end - i - 2));
                    string where = Path.GetFileName(file) + ":" + (i + 1);
                    yield return new TestCaseData(where, m.Groups[1].Value, quoted).SetName("Example_" + where.Replace('.', '_').Replace(':', '_') + "_MatchesTheCli");
                }
            }
        }

        [TestCaseSource(nameof(Examples))]
        public void Example(string where, string command, string quoted)
        {
            string printed = Run(command.Split(' ', StringSplitOptions.RemoveEmptyEntries));

            using JsonDocument doc = JsonDocument.Parse(quoted), now = JsonDocument.Parse(printed);
            string difference = Subset(doc.RootElement, now.RootElement, "$");
            Assert.That(difference, Is.Null, "the example at " + where + k_Fix + ": " + difference);
        }

        /// <summary>The CLI's stdout for <paramref name="args"/> given relative to the package root, with the root taken out again.</summary>
        static string Run(string[] args)
        {
            string root = Root;
            string[] absolute = args.Select(a => a.StartsWith("Headless~", StringComparison.Ordinal) ? Path.Combine(root, a) : a).ToArray();
            CliRun run = CliRun.Of(absolute);
            Assert.That(run.ExitCode, Is.EqualTo(0), string.Join(" ", args) + ": " + run.Stderr);
            return run.Stdout.Replace(root + Path.DirectorySeparatorChar, "");
        }

        /// <summary>Null when every value in <paramref name="quoted"/> equals the one at the same place in <paramref name="now"/>; else where and how they differ.</summary>
        static string Subset(JsonElement quoted, JsonElement now, string path)
        {
            if (quoted.ValueKind != now.ValueKind && !(IsBool(quoted) && IsBool(now)))
                return path + ": quoted " + quoted.GetRawText() + ", now " + now.GetRawText();
            switch (quoted.ValueKind)
            {
                case JsonValueKind.Object:
                    foreach (JsonProperty p in quoted.EnumerateObject())
                    {
                        if (!now.TryGetProperty(p.Name, out JsonElement value)) return path + "." + p.Name + ": no longer printed";
                        string d = Subset(p.Value, value, path + "." + p.Name);
                        if (d != null) return d;
                    }
                    return null;
                case JsonValueKind.Array:
                    if (quoted.GetArrayLength() != now.GetArrayLength())
                        return path + ": " + quoted.GetArrayLength() + " elements quoted, " + now.GetArrayLength() + " now";
                    for (int i = 0; i < quoted.GetArrayLength(); i++)
                    {
                        string d = Subset(quoted[i], now[i], path + "[" + i + "]");
                        if (d != null) return d;
                    }
                    return null;
                case JsonValueKind.Number:
                    return quoted.GetDouble() == now.GetDouble() ? null : path + ": quoted " + quoted.GetRawText() + ", now " + now.GetRawText();
                default:
                    return quoted.GetRawText() == now.GetRawText() ? null : path + ": quoted " + quoted.GetRawText() + ", now " + now.GetRawText();
            }
        }

        static bool IsBool(JsonElement e) => e.ValueKind == JsonValueKind.True || e.ValueKind == JsonValueKind.False;

        static string FirstDifference(string a, string b)
        {
            string[] x = a.Split('\n'), y = b.Split('\n');
            for (int i = 0; i < Math.Max(x.Length, y.Length); i++)
            {
                string l = i < x.Length ? x[i] : "(end)", r = i < y.Length ? y[i] : "(end)";
                if (l != r) return " (first difference at line " + (i + 1) + ": committed " + Clip(l) + ", drawn now " + Clip(r) + ")";
            }
            return "";
        }

        static string Clip(string s) => s.Length > 120 ? s.Substring(0, 120) + "…" : s;

        /// <summary>Width and height from a PNG's IHDR chunk (bytes 16–23, big-endian), after the 8-byte signature.</summary>
        static (int, int) PngSize(string path)
        {
            byte[] head = new byte[24];
            using (FileStream f = File.OpenRead(path))
                Assert.That(f.Read(head, 0, 24), Is.EqualTo(24), path + " is too short for a PNG");
            Assert.That(head.Take(8), Is.EqualTo(new byte[] { 137, 80, 78, 71, 13, 10, 26, 10 }), path + " is not a PNG");
            int width = (head[16] << 24) | (head[17] << 16) | (head[18] << 8) | head[19];
            int height = (head[20] << 24) | (head[21] << 16) | (head[22] << 8) | head[23];
            return (width, height);
        }
    }
}
