using System.Text.Json;

namespace Touchdown.Cli
{
    /// <summary>
    /// A bad value found by one of the scenario converters, in plain words. System.Text.Json fills <see cref="JsonException.Path"/>
    /// with the path of the value being read; <see cref="SubPath"/> goes below it (e.g. <c>[1]</c> for the second number of <c>[x, y]</c>).
    /// </summary>
    internal sealed class ScenarioJsonException : JsonException
    {
        public ScenarioJsonException(string problem, string subPath = "")
            : base(problem)
        {
            Problem = problem;
            SubPath = subPath;
        }

        /// <summary>What is wrong, e.g. <c>expected a finite number, got a string "six"</c>.</summary>
        public string Problem { get; }

        /// <summary>Appended to the path System.Text.Json reports; "" when the problem is the whole value.</summary>
        public string SubPath { get; }
    }
}
