using System;
using System.IO;
using System.Text.Json;

namespace Touchdown.Cli.Tests
{
    /// <summary>One in-process run of the CLI through <see cref="Program.Run(string[], TextWriter, TextWriter)"/>.</summary>
    internal sealed class CliRun
    {
        public int ExitCode;
        public string Stdout;
        public string Stderr;

        public static CliRun Of(params string[] args) => WithInput(Array.Empty<byte>(), args);

        /// <summary>Runs with <paramref name="stdin"/> as standard input.</summary>
        public static CliRun WithInput(byte[] stdin, params string[] args)
        {
            var stdout = new StringWriter();
            var stderr = new StringWriter();
            int code = Program.Run(args, new MemoryStream(stdin), stdout, stderr);
            return new CliRun { ExitCode = code, Stdout = stdout.ToString(), Stderr = stderr.ToString() };
        }

        /// <summary>The non-empty lines written to stderr.</summary>
        public string[] ErrorLines => Stderr.Split(new[] { '\n', '\r' }, StringSplitOptions.RemoveEmptyEntries);

        public JsonElement Json => JsonDocument.Parse(Stdout).RootElement;

        /// <summary>The <c>predict</c> result of the scenario called <paramref name="name"/>.</summary>
        public JsonElement Result(string name)
        {
            foreach (JsonElement r in Json.GetProperty("results").EnumerateArray())
                if (r.GetProperty("name").GetString() == name) return r;
            throw new InvalidOperationException("no result named " + name + " in " + Stdout);
        }
    }
}
