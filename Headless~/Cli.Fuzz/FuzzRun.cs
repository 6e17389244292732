using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;

namespace Touchdown.Cli.Fuzz
{
    /// <summary>One input run through <c>touchdown predict</c> in-process, and the checks every run must pass.</summary>
    internal static class FuzzRun
    {
        /// <summary>
        /// Most processor time one input may take (parse, build the world, predict), seconds. Processor time, not wall time, so
        /// a busy machine does not fail the run; an input that never ends is caught by <see cref="HangSeconds"/>.
        /// </summary>
        public const double TimeLimitSeconds = 2.0;

        /// <summary>Wall time after which an input counts as hanging, seconds.</summary>
        public const double HangSeconds = 60.0;

        /// <summary>Runs <paramref name="input"/> from <paramref name="file"/>; returns null when every promise holds, else what broke.</summary>
        public static string Check(byte[] input, string file, List<string> options, out int exitCode, out string stderr, out double seconds)
        {
            File.WriteAllBytes(file, input);
            var args = new List<string> { "predict", file };
            args.AddRange(options);
            var stdout = new StringWriter();
            var errors = new StringWriter();
            Process self = Process.GetCurrentProcess();
            TimeSpan cpuBefore = self.TotalProcessorTime;
            var clock = Stopwatch.StartNew();
            Task<int> run = Task.Run(() => Program.Run(args.ToArray(), stdout, errors));
            bool finished;
            try
            {
                finished = run.Wait(TimeSpan.FromSeconds(HangSeconds));
            }
            catch (AggregateException e)
            {
                exitCode = -1;
                stderr = errors.ToString();
                seconds = clock.Elapsed.TotalSeconds;
                return "an exception escaped Program.Run: " + e.InnerException;
            }
            if (!finished)
            {
                exitCode = -1;
                stderr = "";
                seconds = clock.Elapsed.TotalSeconds;
                return "no answer within " + HangSeconds + " s (hang?)";
            }
            self.Refresh();
            seconds = (self.TotalProcessorTime - cpuBefore).TotalSeconds;
            exitCode = run.Result;
            stderr = errors.ToString();
            if (seconds > TimeLimitSeconds)
                return "took " + seconds.ToString("0.00") + " s of processor time, more than " + TimeLimitSeconds + " s";
            if (exitCode != Program.ExitOk && exitCode != Program.ExitBadInput)
                return "exit code " + exitCode + " (expected 0 or 2)";
            string output = stdout.ToString();
            if (output.Length > 0 && !IsJson(output))
                return "stdout is not valid JSON";
            if (exitCode == Program.ExitOk)
            {
                if (output.Length == 0) return "exit 0 with nothing on stdout";
                if (stderr.Length > 0) return "exit 0 but stderr is not empty";
                return null;
            }
            if (stderr.Length == 0)
                return "exit 2 with nothing on stderr";
            foreach (string line in stderr.TrimEnd('\n').Split('\n', '\r', '\u0085', '\u2028', '\u2029'))
            {
                if (line.Length == 0)
                    return "an empty line on stderr";
                if (line.StartsWith("   at ", StringComparison.Ordinal) || line.Contains("Exception:", StringComparison.Ordinal))
                    return "a stack trace or exception dump on stderr";
                if (!IsMessage(line, file))
                    return "a stderr line that is not a whole message (location: problem): " + Quote(line, 200);
            }
            return null;
        }

        /// <summary>
        /// One message per line: "location: problem" (the location is the file, a JSON path, a field name or an option, and
        /// may quote the input, so it can be almost anything), or a command-line parse error ending with "(see --help)".
        /// A line without ": " is the broken-off tail of a message that contained a line break.
        /// </summary>
        static bool IsMessage(string line, string file) =>
            line.Contains(": ", StringComparison.Ordinal) && !char.IsWhiteSpace(line[0]) || line.EndsWith("(see --help)", StringComparison.Ordinal);

        static bool IsJson(string text)
        {
            try
            {
                using (JsonDocument.Parse(text))
                    return true;
            }
            catch (JsonException)
            {
                return false;
            }
        }

        /// <summary>Printable, escaped text of at most <paramref name="max"/> characters.</summary>
        public static string Quote(string text, int max)
        {
            var quoted = new StringBuilder();
            foreach (char c in text.Length > max ? text.Substring(0, max) : text)
            {
                if (c == '\\') quoted.Append("\\\\");
                else if (c < ' ' || c > '~') quoted.Append("\\u").Append(((int)c).ToString("x4"));
                else quoted.Append(c);
            }
            return quoted.Append(text.Length > max ? "… (" + text.Length + " chars)" : "").ToString();
        }
    }
}
