using System;
using System.CommandLine;
using System.CommandLine.Parsing;
using System.IO;

namespace Touchdown.Cli
{
    /// <summary>
    /// Entry point of <c>touchdown</c>, the headless CLI: <c>predict</c> prints where and when each scenario's body lands
    /// (JSON), <c>plan</c> the launch velocity that lands on each scenario's target, <c>draw</c> renders the scenes and predicted arcs as SVG or PNG, <c>legs</c> draws the Landing Legs sample's
    /// pose at touchdown. Exit codes: 0 success, 2 bad input (one line per problem on stderr), 1 an internal error.
    /// </summary>
    public static class Program
    {
        /// <summary>Exit code for success.</summary>
        public const int ExitOk = 0;

        /// <summary>Exit code for an internal error (a bug): one line on stderr, never a stack trace.</summary>
        public const int ExitInternalError = 1;

        /// <summary>Exit code for bad input: unreadable or invalid scenario file, bad option, unwritable output.</summary>
        public const int ExitBadInput = 2;

        /// <summary>Runs the CLI on the process's console.</summary>
        /// <param name="args">Command-line arguments.</param>
        /// <returns>The process exit code.</returns>
        public static int Main(string[] args)
        {
            // Buffered, flushed once at the end: a long file writes a line per scenario, and a flush per line costs more than the prediction.
            var encoding = new System.Text.UTF8Encoding(false);
            using (Stream stdin = Console.OpenStandardInput())
            using (var stdout = new StreamWriter(Console.OpenStandardOutput(), encoding, 1 << 16) { AutoFlush = false })
            using (var stderr = new StreamWriter(Console.OpenStandardError(), encoding, 1 << 12) { AutoFlush = false })
                return Run(args, stdin, stdout, stderr);
        }

        /// <summary>Runs the CLI in-process with nothing on standard input.</summary>
        /// <param name="args">Command-line arguments, e.g. <c>predict scene.json --model analytic</c>.</param>
        /// <param name="stdout">Receives the JSON or SVG output and help text.</param>
        /// <param name="stderr">Receives one line per problem.</param>
        /// <returns>0 on success, 2 on bad input, 1 on an internal error.</returns>
        public static int Run(string[] args, TextWriter stdout, TextWriter stderr) => Run(args, Stream.Null, stdout, stderr);

        /// <summary>Runs the CLI in-process (the tests' entry): everything goes to the given streams.</summary>
        /// <param name="args">Command-line arguments.</param>
        /// <param name="stdin">Read when the scenario file is <c>-</c>.</param>
        /// <param name="stdout">Receives the JSON or SVG output and help text.</param>
        /// <param name="stderr">Receives one line per problem.</param>
        /// <returns>0 on success, 2 on bad input, 1 on an internal error.</returns>
        public static int Run(string[] args, Stream stdin, TextWriter stdout, TextWriter stderr)
        {
            var io = new CliStreams(stdin, stdout, stderr);
            try
            {
                RootCommand root = Commands.Build(io);
                ParseResult parse = root.Parse(args ?? Array.Empty<string>());
                if (parse.Errors.Count > 0)
                {
                    string unknown = UnknownCommand(args);
                    if (unknown != null)
                    {
                        stderr.WriteLine(InputException.OneLine(unknown) + ": unknown command (expected " + string.Join(", ", Commands.Names) + ")"
                            + Suggestion.For(unknown, Commands.Names));
                        return ExitBadInput;
                    }
                    stderr.WriteLine(InputException.OneLine(MostTelling(parse).Message) + " (see --help)");
                    return ExitBadInput;
                }
                var configuration = new InvocationConfiguration { Output = stdout, Error = stderr, EnableDefaultExceptionHandler = false };
                return parse.Invoke(configuration);
            }
            catch (InputException e)
            {
                stderr.WriteLine(e.Message);
                return ExitBadInput;
            }
            catch (Exception e)
            {
                // Last resort: a bug must still end with one line and exit 1, never a stack trace.
                stderr.WriteLine("internal error: " + e.GetType().Name + ": " + InputException.OneLine(e.Message));
                return ExitInternalError;
            }
        }

        /// <summary>
        /// The one parse error to print: an unknown option (System.CommandLine then also complains about its value, a second
        /// error about the same mistake), else the first.
        /// </summary>
        static ParseError MostTelling(ParseResult parse)
        {
            foreach (ParseError error in parse.Errors)
                if (error.Message.Contains(": unknown option", StringComparison.Ordinal)) return error;
            return parse.Errors[0];
        }

        /// <summary>The first argument when it is meant as a command (not an option) but names none; else null.</summary>
        static string UnknownCommand(string[] args)
        {
            if (args == null || args.Length == 0 || args[0].StartsWith("-", StringComparison.Ordinal)) return null;
            return Array.IndexOf(Commands.Names, args[0]) < 0 ? args[0] : null;
        }
    }
}
