using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Text.RegularExpressions;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// Runs <c>Headless~/Tools/format.sh --verify-no-changes</c> (dotnet format whitespace over every C# file of the package
    /// and the harness, by the root .editorconfig) and reports the files it would change.
    /// </summary>
    public static class FormattingCheck
    {
        static readonly Regex s_Problem = new Regex(@"^(?<file>.+?\.cs)\(\d+,\d+\): (error|warning) WHITESPACE", RegexOptions.Multiline);

        /// <summary>The result of one run: its exit code, the files it would change (package-relative, sorted) and its whole output.</summary>
        public sealed class Result
        {
            /// <summary>The formatter's exit code: 0 when nothing would change.</summary>
            public int ExitCode;

            /// <summary>Files the formatter would change.</summary>
            public List<string> Files = new List<string>();

            /// <summary>Standard output and error, for the failure message.</summary>
            public string Output;
        }

        /// <summary>Runs the check on the package at <paramref name="root"/>; waits at most <paramref name="timeout"/>.</summary>
        public static Result Run(string root, TimeSpan timeout)
        {
            var start = new ProcessStartInfo("bash")
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
                WorkingDirectory = root,
            };
            start.ArgumentList.Add(Path.Combine(root, "Headless~", "Tools", "format.sh"));
            start.ArgumentList.Add("--verify-no-changes");
            using (Process process = Process.Start(start))
            {
                var stderr = process.StandardError.ReadToEndAsync();
                string stdout = process.StandardOutput.ReadToEnd();
                if (!process.WaitForExit((int)timeout.TotalMilliseconds))
                {
                    process.Kill(true);
                    return new Result { ExitCode = -1, Output = "format.sh took longer than " + timeout + "\n" + stdout };
                }
                var result = new Result { ExitCode = process.ExitCode, Output = stdout + stderr.Result };
                var files = new SortedSet<string>(StringComparer.Ordinal);
                foreach (Match m in s_Problem.Matches(result.Output))
                    files.Add(RepoFiles.Relative(root, m.Groups["file"].Value.Trim()));
                result.Files.AddRange(files);
                return result;
            }
        }
    }
}
