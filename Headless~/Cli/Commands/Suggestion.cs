using System;
using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>"Did you mean ...?" for a mistyped command or option: the closest known name within a small edit distance.</summary>
    internal static class Suggestion
    {
        /// <summary><c> (did you mean draw?)</c>, or "" when nothing known is close to <paramref name="typed"/>.</summary>
        public static string For(string typed, IEnumerable<string> known)
        {
            string best = null;
            int bestDistance = int.MaxValue;
            foreach (string name in known)
            {
                int d = Distance(typed.ToLowerInvariant(), name);
                if (d < bestDistance)
                {
                    best = name;
                    bestDistance = d;
                }
            }
            int allowed = Math.Max(1, typed.Length / 3);
            return best != null && bestDistance <= allowed ? " (did you mean " + best + "?)" : "";
        }

        /// <summary>Levenshtein distance, with a swap of two neighbouring letters counted as one edit.</summary>
        static int Distance(string a, string b)
        {
            var d = new int[a.Length + 1, b.Length + 1];
            for (int i = 0; i <= a.Length; i++) d[i, 0] = i;
            for (int j = 0; j <= b.Length; j++) d[0, j] = j;
            for (int i = 1; i <= a.Length; i++)
            {
                for (int j = 1; j <= b.Length; j++)
                {
                    int cost = a[i - 1] == b[j - 1] ? 0 : 1;
                    d[i, j] = Math.Min(Math.Min(d[i - 1, j] + 1, d[i, j - 1] + 1), d[i - 1, j - 1] + cost);
                    if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                        d[i, j] = Math.Min(d[i, j], d[i - 2, j - 2] + 1);
                }
            }
            return d[a.Length, b.Length];
        }
    }
}
