using System.Collections.Generic;
using System.Globalization;
using System.Text;

namespace Touchdown.Cli
{
    /// <summary>
    /// JSON paths as the messages write them (<c>scenarios[3].body.velocity[1]</c>), and the segments of the paths
    /// System.Text.Json reports (<c>$.body.velocity</c>, <c>$['odd name'][2]</c>). A segment is a field name or an index.
    /// </summary>
    internal static class JsonPathText
    {
        public static string Index(string path, int index) => path + "[" + index.ToString(CultureInfo.InvariantCulture) + "]";

        public static string Member(string path, string name) => path.Length == 0 ? name : path + "." + name;

        /// <summary>The segments of a System.Text.Json path; names are strings, indices boxed ints.</summary>
        public static List<object> Segments(string stjPath)
        {
            var segments = new List<object>();
            if (string.IsNullOrEmpty(stjPath)) return segments;
            int i = stjPath[0] == '$' ? 1 : 0;
            while (i < stjPath.Length)
            {
                if (stjPath[i] == '.')
                {
                    int end = i + 1;
                    while (end < stjPath.Length && stjPath[end] != '.' && stjPath[end] != '[') end++;
                    segments.Add(stjPath.Substring(i + 1, end - i - 1));
                    i = end;
                }
                else if (stjPath[i] == '[' && i + 1 < stjPath.Length && stjPath[i + 1] == '\'')
                {
                    var name = new StringBuilder();
                    int j = i + 2;
                    for (; j < stjPath.Length; j++)
                    {
                        if (stjPath[j] == '\'' && j + 1 < stjPath.Length && stjPath[j + 1] == ']') break;
                        name.Append(stjPath[j]);
                    }
                    segments.Add(name.ToString());
                    i = j + 2;
                }
                else if (stjPath[i] == '[')
                {
                    int end = stjPath.IndexOf(']', i);
                    if (end < 0) break;
                    segments.Add(int.TryParse(stjPath.Substring(i + 1, end - i - 1), NumberStyles.Integer, CultureInfo.InvariantCulture, out int n)
                        ? (object)n : stjPath.Substring(i + 1, end - i - 1));
                    i = end + 1;
                }
                else
                {
                    break;
                }
            }
            return segments;
        }

        /// <summary><paramref name="basePath"/> followed by <paramref name="segments"/>, written as the messages write paths.</summary>
        public static string Join(string basePath, IEnumerable<object> segments)
        {
            string path = basePath;
            foreach (object segment in segments)
                path = segment is int index ? Index(path, index) : Member(path, (string)segment);
            return path;
        }
    }
}
