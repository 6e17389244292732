using System.Text.Json;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>
    /// The System.Text.Json settings for scenario models: camelCase names, unknown and duplicate fields rejected, and converters
    /// that read every value strictly and explain a bad one in plain words (<see cref="ScenarioJsonException"/>).
    /// </summary>
    internal static class ScenarioJsonOptions
    {
        /// <summary>The shared, read-only options.</summary>
        public static readonly JsonSerializerOptions Value = Create();

        static JsonSerializerOptions Create()
        {
            var options = new JsonSerializerOptions
            {
                PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
                UnmappedMemberHandling = JsonUnmappedMemberHandling.Disallow,
                AllowDuplicateProperties = false,
                ReadCommentHandling = JsonCommentHandling.Skip,
                MaxDepth = ScenarioFile.MaxDepth,
            };
            options.Converters.Add(new FloatConverter());
            options.Converters.Add(new OptionalFloatConverter());
            options.Converters.Add(new IntegerConverter());
            options.Converters.Add(new OptionalIntegerConverter());
            options.Converters.Add(new TextConverter());
            options.Converters.Add(new FlagConverter());
            options.Converters.Add(new Vector2Converter());
            options.Converters.Add(new OptionalVector2Converter());
            options.Converters.Add(new PointsConverter());
            options.Converters.Add(new CollisionDetectionConverter());
            options.MakeReadOnly(populateMissingResolver: true);
            return options;
        }
    }
}
