using System.Globalization;
using System.Text.Json;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// A ball (radius <see cref="Radius"/>) at rest with its bottom at (x0, h) over flat ground y = 0 (terrain[0]), no contact skin,
    /// g = 9.81 downwards: it falls h before it touches. (A ball rather than a point: a point that bounces starts its next flight on
    /// the surface itself, which the analytic model reports as started-inside.)
    /// </summary>
    internal static class DropScene
    {
        public const double G = 9.81;

        public const double Radius = 0.1;

        static string N(double v) => v.ToString("R", CultureInfo.InvariantCulture);

        /// <param name="height">Drop height (m).</param>
        /// <param name="body">Extra body fields, e.g. <c>, "restitution": 0.5</c>.</param>
        /// <param name="terrain">Extra terrain elements after the ground, each starting with a comma.</param>
        /// <param name="predictor">Extra predictor fields, e.g. <c>, "bounces": 4</c>.</param>
        public static string Json(double height, string body, string terrain, string predictor, double x0 = 0) =>
            @"{""scenarios"": [{""name"": ""drop"", ""gravity"": [0, -" + N(G) + @"], ""fixedDeltaTime"": 0.02, ""contactOffset"": 0,
  ""body"": {""position"": [" + N(x0) + ", " + N(height + Radius) + @"], ""velocity"": [0, 0], ""shape"": {""type"": ""circle"", ""radius"": " + N(Radius) + "}" + body + @"},
  ""terrain"": [{""type"": ""edge-chain"", ""points"": [[-20, 0], [20, 0]]}" + terrain + @"],
  ""predictor"": {""timeStep"": 0.01, ""maxSteps"": 1000" + predictor + @"}
}]}";

        /// <summary>Runs <c>predict</c> with <paramref name="model"/> and returns the one result.</summary>
        public static JsonElement Predict(string json, string model)
        {
            CliRun run = CliRun.Of("predict", TempFiles.Write(json), "--model", model);
            NUnit.Framework.Assert.That(run.ExitCode, NUnit.Framework.Is.EqualTo(0), run.Stderr);
            return run.Json.GetProperty("results")[0];
        }

        public static double Y(JsonElement vector) => vector[1].GetDouble();
    }
}
