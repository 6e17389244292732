using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>Reads a whole scenario file given as text into a list (built-in scenes and tests; commands stream <see cref="ScenarioFile.Entries"/>).</summary>
    internal static class ScenarioParser
    {
        /// <summary>Parses and checks <paramref name="json"/>; <paramref name="source"/> names the file in file-level errors.</summary>
        public static List<ScenarioEntry> Parse(string json, string source) => new List<ScenarioEntry>(ScenarioFile.FromText(json, source).Entries());
    }
}
