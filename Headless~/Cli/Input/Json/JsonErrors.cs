using System;
using System.Collections.Generic;
using System.Text.Json;
using System.Text.Json.Serialization.Metadata;

namespace Touchdown.Cli
{
    /// <summary>
    /// Turns a <see cref="JsonException"/> from deserializing a scenario model into one plain-words <see cref="InputException"/>
    /// at the JSON path of the problem. The converters' own problems (<see cref="ScenarioJsonException"/>) are already in words;
    /// for System.Text.Json's structural ones (a missing <c>[JsonRequired]</c> field, an unmapped or duplicate field, an object
    /// where an array belongs) the path it reports is followed through the models' metadata and the parsed JSON to say which.
    /// </summary>
    internal static class JsonErrors
    {
        static readonly Dictionary<Type, string> s_Words = new Dictionary<Type, string>
        {
            { typeof(ScenarioModel), "a scenario" },
            { typeof(BodyModel), "a body" },
            { typeof(ShapeModel), "a body shape" },
            { typeof(TerrainModel), "a terrain shape" },
            { typeof(PredictorModel), "predictor settings" },
            { typeof(TargetModel), "a target" },
            { typeof(List<TerrainModel>), "an array of terrain shapes" },
        };

        /// <summary>What a model type is called in messages ("a body").</summary>
        public static string Words(Type type) => s_Words.TryGetValue(type, out string words) ? words : "a value";

        /// <summary>Explains <paramref name="e"/>, thrown while reading <paramref name="root"/> as <paramref name="rootType"/>, found at <paramref name="basePath"/>.</summary>
        public static InputException Explain(JsonException e, JsonElement root, Type rootType, string basePath)
        {
            List<object> segments = JsonPathText.Segments(e.Path);
            if (e is ScenarioJsonException own)
                return new InputException(JsonPathText.Join(basePath, segments) + own.SubPath, own.Problem);
            Type type = rootType;
            JsonElement element = root;
            string path = basePath;
            foreach (object segment in segments)
            {
                if (segment is int index)
                {
                    Type item = Info(type).ElementType;
                    if (item == null || element.ValueKind != JsonValueKind.Array || index >= element.GetArrayLength()) break;
                    element = element[index];
                    type = item;
                    path = JsonPathText.Index(path, index);
                    continue;
                }
                string name = segment as string;
                InputException problem = FieldProblem(element, type, path);
                if (problem != null) return problem;
                JsonPropertyInfo property = Property(type, name);
                if (property == null || !element.TryGetProperty(name, out JsonElement child)) break;
                element = child;
                type = property.PropertyType;
                path = JsonPathText.Member(path, name);
            }
            return ShapeProblem(element, type, path) ?? new InputException(path, FirstSentence(e.Message));
        }

        /// <summary>A value of the wrong kind, or an object with an unknown, duplicate or missing field; null when none.</summary>
        static InputException ShapeProblem(JsonElement element, Type type, string path)
        {
            JsonTypeInfo info = Info(type);
            if (info.Kind == JsonTypeInfoKind.Object)
            {
                if (element.ValueKind != JsonValueKind.Object)
                    return new InputException(path, "expected " + Words(type) + " (an object), got " + JsonToken.Describe(element));
                InputException problem = FieldProblem(element, type, path);
                if (problem != null) return problem;
                foreach (JsonPropertyInfo property in info.Properties)
                {
                    if (property.IsRequired && !element.TryGetProperty(property.Name, out _))
                        return new InputException(JsonPathText.Member(path, property.Name), "missing required field");
                }
            }
            else if (info.Kind == JsonTypeInfoKind.Enumerable && element.ValueKind != JsonValueKind.Array)
            {
                return new InputException(path, "expected " + Words(type) + ", got " + JsonToken.Describe(element));
            }
            return null;
        }

        /// <summary>The first unknown or repeated field of the object <paramref name="element"/>, in file order; null when none.</summary>
        static InputException FieldProblem(JsonElement element, Type type, string path)
        {
            if (element.ValueKind != JsonValueKind.Object || Info(type).Kind != JsonTypeInfoKind.Object) return null;
            var seen = new HashSet<string>(StringComparer.Ordinal);
            foreach (JsonProperty field in element.EnumerateObject())
            {
                string at = JsonPathText.Member(path, field.Name);
                if (Property(type, field.Name) == null)
                    return new InputException(at, "unknown field (expected one of: " + FieldNames(type) + ")");
                if (!seen.Add(field.Name))
                    return new InputException(at, "duplicate field");
            }
            return null;
        }

        static JsonTypeInfo Info(Type type) => ScenarioJsonOptions.Value.GetTypeInfo(type);

        static JsonPropertyInfo Property(Type type, string name)
        {
            foreach (JsonPropertyInfo property in Info(type).Properties)
                if (property.Name == name) return property;
            return null;
        }

        /// <summary>The JSON names of a model's fields, as a list for messages.</summary>
        public static string FieldNames(Type type)
        {
            var names = new List<string>();
            foreach (JsonPropertyInfo property in Info(type).Properties) names.Add(property.Name);
            return string.Join(", ", names);
        }

        static string FirstSentence(string message)
        {
            int cut = message.IndexOf(" Path:", StringComparison.Ordinal);
            return (cut > 0 ? message.Substring(0, cut) : message).Trim();
        }
    }
}
