namespace Touchdown.Cli
{
    /// <summary>
    /// The scenes <c>legs</c> draws when no file is given, in the scenario format: the sample's 0.5 × 1.6 m capsule landing on
    /// flat ground, on a 20° slope and at a step edge (one foot on the ledge, the other reaching for the ground below it).
    /// </summary>
    internal static class LegScenes
    {
        public const string Name = "(built-in leg scenes)";

        public const string Json = @"{""scenarios"": [
  {
    ""name"": ""flat ground"",
    ""gravity"": [0, -9.81],
    ""fixedDeltaTime"": 0.02,
    ""body"": {""position"": [0, 1.9], ""velocity"": [3.4, 3], ""shape"": {""type"": ""capsule"", ""size"": [0.5, 1.6]}},
    ""terrain"": [{""type"": ""edge-chain"", ""points"": [[-2, 0], [6, 0]]}],
    ""predictor"": {""timeStep"": 0.02, ""maxSteps"": 300}
  },
  {
    ""name"": ""20\u00b0 slope"",
    ""gravity"": [0, -9.81],
    ""fixedDeltaTime"": 0.02,
    ""body"": {""position"": [0, 2.4], ""velocity"": [3, 2.6], ""shape"": {""type"": ""capsule"", ""size"": [0.5, 1.6]}},
    ""terrain"": [{""type"": ""edge-chain"", ""points"": [[-2, 0], [0.8, 0], [6, 1.8926]]}],
    ""predictor"": {""timeStep"": 0.02, ""maxSteps"": 300}
  },
  {
    ""name"": ""step edge"",
    ""gravity"": [0, -9.81],
    ""fixedDeltaTime"": 0.02,
    ""body"": {""position"": [0, 2.3], ""velocity"": [1.4, 2.6], ""shape"": {""type"": ""capsule"", ""size"": [0.5, 1.6]}},
    ""terrain"": [{""type"": ""edge-chain"", ""points"": [[-2, 0.15], [1.2, 0.15], [1.2, 0], [6, 0]]}],
    ""predictor"": {""timeStep"": 0.02, ""maxSteps"": 300}
  }
]}";
    }
}
