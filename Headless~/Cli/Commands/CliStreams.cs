using System.IO;

namespace Touchdown.Cli
{
    /// <summary>The standard streams a run of the CLI uses: the console's, or a test's.</summary>
    internal sealed class CliStreams
    {
        public CliStreams(Stream stdin, TextWriter stdout, TextWriter stderr)
        {
            Stdin = stdin;
            Stdout = stdout;
            Stderr = stderr;
        }

        /// <summary>Read when the scenario file is <c>-</c>.</summary>
        public Stream Stdin { get; }

        /// <summary>Receives the JSON or SVG output and help text.</summary>
        public TextWriter Stdout { get; }

        /// <summary>Receives one line per problem.</summary>
        public TextWriter Stderr { get; }
    }
}
