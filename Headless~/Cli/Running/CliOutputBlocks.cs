using System;
using System.Text;
using System.Text.RegularExpressions;

namespace Touchdown.Cli
{
    /// <summary>
    /// Example output in the documentation, kept true by regenerating it. A block is written
    /// <c>&lt;!-- cli-output: ARGS --&gt;</c>, a fenced code block, then <c>&lt;!-- end cli-output --&gt;</c>; ARGS are the CLI's
    /// arguments (space-separated, paths relative to the repository root) and the fence holds what the CLI prints on stdout.
    /// </summary>
    internal static class CliOutputBlocks
    {
        static readonly Regex s_Block = new Regex(
            @"(?<head><!-- cli-output: (?<args>[^\r\n]*?) -->\r?\n```(?<lang>[a-z]*)\r?\n)(?<body>.*?)(?<tail>```\r?\n<!-- end cli-output -->)",
            RegexOptions.Singleline | RegexOptions.CultureInvariant);

        /// <summary>
        /// <paramref name="markdown"/> with every block's body replaced by what <paramref name="run"/> prints for its arguments.
        /// </summary>
        /// <param name="markdown">A documentation page.</param>
        /// <param name="run">Runs the CLI on the arguments and returns its stdout (the tests and the regeneration command run it in-process).</param>
        public static string Refresh(string markdown, Func<string[], string> run) =>
            s_Block.Replace(markdown, m =>
            {
                string output = run(m.Groups["args"].Value.Split(' ', StringSplitOptions.RemoveEmptyEntries)).Replace("\r\n", "\n");
                if (!output.EndsWith("\n", StringComparison.Ordinal)) output += "\n";
                return m.Groups["head"].Value + output + m.Groups["tail"].Value;
            });

        /// <summary>Stdout of an in-process run with <paramref name="root"/> as the folder relative paths start from.</summary>
        /// <param name="root">The repository root.</param>
        /// <param name="args">CLI arguments; those naming a file under <paramref name="root"/> are passed as absolute paths.</param>
        public static string RunFrom(string root, string[] args)
        {
            var passed = new string[args.Length];
            for (int i = 0; i < args.Length; i++)
            {
                string full = System.IO.Path.Combine(root, args[i]);
                passed[i] = !args[i].StartsWith("-", StringComparison.Ordinal) && System.IO.File.Exists(full) ? full : args[i];
            }
            var stdout = new System.IO.StringWriter();
            var stderr = new System.IO.StringWriter();
            int code = Program.Run(passed, stdout, stderr);
            if (code != Program.ExitOk)
                throw new InvalidOperationException("touchdown " + string.Join(" ", args) + " exited with " + code + ": " + stderr);
            var text = new StringBuilder(stdout.ToString());
            for (int i = 0; i < args.Length; i++)
                if (!ReferenceEquals(passed[i], args[i])) text.Replace(JsonText(passed[i]), JsonText(args[i]));
            return text.ToString();
        }

        /// <summary>A path as the JSON output writes it (a JSON string's contents).</summary>
        static string JsonText(string path)
        {
            string quoted = System.Text.Json.JsonSerializer.Serialize(path,
                new System.Text.Json.JsonSerializerOptions { Encoder = System.Text.Encodings.Web.JavaScriptEncoder.UnsafeRelaxedJsonEscaping });
            return quoted.Substring(1, quoted.Length - 2);
        }
    }
}
