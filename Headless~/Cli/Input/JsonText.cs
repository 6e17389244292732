using System;
using System.Text.Json;

namespace Touchdown.Cli
{
    /// <summary>
    /// System.Text.Json accepts string escapes that are not valid text (an unpaired surrogate such as <c>"\ud800"</c>) and
    /// only fails when the string is read. This checks every string and field name once, up front, so such a file is
    /// reported as bad input at its JSON path instead of failing later as an internal error.
    /// </summary>
    internal static class JsonText
    {
        public static void CheckStrings(JsonElement value, string path, string source)
        {
            switch (value.ValueKind)
            {
                case JsonValueKind.Object:
                    foreach (JsonProperty property in value.EnumerateObject())
                    {
                        string name;
                        try
                        {
                            name = property.Name;
                        }
                        catch (InvalidOperationException)
                        {
                            throw new InputException(path.Length == 0 ? source : path, "a field name is not valid text (an unpaired surrogate escape such as \\ud800)");
                        }
                        CheckStrings(property.Value, JsonPathText.Member(path, name), source);
                    }
                    break;
                case JsonValueKind.Array:
                    int index = 0;
                    foreach (JsonElement item in value.EnumerateArray())
                        CheckStrings(item, JsonPathText.Index(path, index++), source);
                    break;
                case JsonValueKind.String:
                    try
                    {
                        value.GetString();
                    }
                    catch (InvalidOperationException)
                    {
                        throw new InputException(path.Length == 0 ? source : path, "not valid text (an unpaired surrogate escape such as \\ud800)");
                    }
                    break;
            }
        }
    }
}
