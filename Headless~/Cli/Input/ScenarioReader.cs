using System.Text.Json;

namespace Touchdown.Cli
{
    /// <summary>
    /// Reads one element of a file's <c>scenarios</c> array into a <see cref="ScenarioEntry"/>: deserialized into
    /// <see cref="ScenarioModel"/> with System.Text.Json, checked and built by <see cref="ScenarioBuilder"/>, its terrain turned
    /// into reference-caster geometry. A problem rejects only this scenario; its message names the JSON path and the scenario.
    /// </summary>
    internal static class ScenarioReader
    {
        public static ScenarioEntry Read(JsonElement item, int index)
        {
            var entry = new ScenarioEntry { Index = index, Name = PeekName(item) };
            string path = JsonPathText.Index("scenarios", index);
            try
            {
                JsonText.CheckStrings(item, path, path);
                ScenarioModel model;
                try
                {
                    model = item.Deserialize<ScenarioModel>(ScenarioJsonOptions.Value);
                }
                catch (JsonException e)
                {
                    throw JsonErrors.Explain(e, item, typeof(ScenarioModel), path);
                }
                if (model == null) throw new InputException(path, "expected a scenario (an object), got null");
                entry.Scenario = ScenarioBuilder.Build(model, index);
                entry.World = SceneGeometry.Build(entry.Scenario);
            }
            catch (InputException e)
            {
                entry.Scenario = null;
                entry.World = null;
                entry.Error = e.Message + (entry.Name != null ? " (scenario \"" + InputException.OneLine(entry.Name) + "\")" : "");
            }
            return entry;
        }

        /// <summary>
        /// The entry for an element of <c>scenarios</c> that is not an object, described by <paramref name="what"/> (such as
        /// <c>an array</c>): rejected without parsing it, so a long array of such elements stays cheap.
        /// </summary>
        public static ScenarioEntry NotAnObject(int index, string what) => new ScenarioEntry
        {
            Index = index,
            Error = new InputException(JsonPathText.Index("scenarios", index), "expected a scenario (an object), got " + what).Message,
        };

        /// <summary>The scenario's name when it is readable, so even a rejected scenario's message can name it.</summary>
        static string PeekName(JsonElement item)
        {
            try
            {
                if (item.ValueKind != JsonValueKind.Object || !item.TryGetProperty("name", out JsonElement name) || name.ValueKind != JsonValueKind.String)
                    return null;
                string text = name.GetString();
                return text.Length > 0 ? text : null;
            }
            catch (System.InvalidOperationException)
            {
                return null; // not valid text; CheckStrings reports it
            }
        }
    }
}
