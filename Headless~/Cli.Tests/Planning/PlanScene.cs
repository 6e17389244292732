using System.Globalization;
using System.Text.Json;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// A one-scenario plan file: a point body launched from (0, 0) under g = 9.81 downwards with no contact skin, a one-sided
    /// ledge through the target (solid from above only, so a rising arc passes through it), and the target's constraint.
    /// </summary>
    internal static class PlanScene
    {
        public const double G = 9.81;

        static string N(double v) => v.ToString("R", CultureInfo.InvariantCulture);

        /// <param name="x">Target x.</param>
        /// <param name="y">Target y.</param>
        /// <param name="constraint">Extra target fields, e.g. <c>, "speed": 9</c>; empty for the smallest speed.</param>
        /// <param name="body">Extra body fields, e.g. <c>, "linearDamping": 0.5</c>.</param>
        public static string Json(double x, double y, string constraint, string body = "") =>
            @"{""scenarios"": [{""name"": ""plan"", ""gravity"": [0, -" + N(G) + @"], ""fixedDeltaTime"": 0.02, ""contactOffset"": 0,
  ""body"": {""position"": [0, 0], ""shape"": {""type"": ""point""}" + body + @"},
  ""terrain"": [{""type"": ""edge-chain"", ""points"": [[" + N(x - 3) + ", " + N(y) + "], [" + N(x + 3) + ", " + N(y) + @"]], ""twoSided"": false}],
  ""target"": {""point"": [" + N(x) + ", " + N(y) + "]" + constraint + @"},
  ""predictor"": {""timeStep"": 0.01, ""maxSteps"": 2000}
}]}";

        /// <summary>The same scene for <c>predict</c>: the body launched with <paramref name="vx"/>, <paramref name="vy"/>.</summary>
        public static string Launched(double x, double y, float vx, float vy, string body = "") =>
            Json(x, y, "", @", ""velocity"": [" + vx.ToString("R", CultureInfo.InvariantCulture) + ", " + vy.ToString("R", CultureInfo.InvariantCulture) + "]" + body);

        /// <summary>The first result of a plan run.</summary>
        public static JsonElement First(CliRun run) => run.Json.GetProperty("results")[0];

        public static (float X, float Y) Vector(JsonElement e) => (e[0].GetSingle(), e[1].GetSingle());
    }
}
