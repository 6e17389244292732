using System.Collections.Generic;
using System.Text.RegularExpressions;
using UnityEngine;

namespace UnityTwin
{
    /// <summary>The twin side of LogAssert: the expected messages of the running test, matched against <see cref="LogCapture"/>.</summary>
    public static class LogExpectations
    {
        static readonly List<(LogType Type, string Text, Regex Pattern)> s_Expected = new List<(LogType, string, Regex)>();

        internal static bool IgnoreFailing { get; set; }

        internal static void Expect(LogType type, string text, Regex pattern) => s_Expected.Add((type, text, pattern));

        /// <summary>Forgets the expectations (before each test).</summary>
        public static void Clear()
        {
            s_Expected.Clear();
            IgnoreFailing = false;
        }

        /// <summary>Null when every expectation was met and no unexpected error or exception was logged; else what went wrong.</summary>
        public static string Check()
        {
            var pending = new List<(LogType Type, string Text, Regex Pattern)>(s_Expected);
            foreach (LogEntry entry in LogCapture.Entries)
            {
                LogType type = entry.Kind == LogKind.Exception ? LogType.Exception : entry.Kind == LogKind.Error ? LogType.Error
                    : entry.Kind == LogKind.Warning ? LogType.Warning : LogType.Log;
                int match = pending.FindIndex(e => e.Type == type && (e.Pattern != null ? e.Pattern.IsMatch(entry.Message) : e.Text == entry.Message));
                if (match >= 0)
                {
                    pending.RemoveAt(match);
                    continue;
                }
                if (!IgnoreFailing && (type == LogType.Error || type == LogType.Exception))
                    return "Unhandled log message: " + entry;
            }
            if (pending.Count > 0)
                return $"Expected log message not received: [{pending[0].Type}] {pending[0].Text ?? pending[0].Pattern?.ToString()}";
            s_Expected.Clear();
            return null;
        }
    }
}
