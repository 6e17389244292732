using System.Collections.Generic;

namespace UnityTwin
{
    /// <summary>What kind of message a <see cref="LogEntry"/> is.</summary>
    public enum LogKind
    {
        /// <summary>Debug.Log.</summary>
        Log,
        /// <summary>Debug.LogWarning.</summary>
        Warning,
        /// <summary>Debug.LogError.</summary>
        Error,
        /// <summary>An exception a message (Awake, FixedUpdate ...) threw; Unity logs it and goes on.</summary>
        Exception,
    }

    /// <summary>One captured log message.</summary>
    public readonly struct LogEntry
    {
        /// <summary>Its kind.</summary>
        public readonly LogKind Kind;
        /// <summary>The message text.</summary>
        public readonly string Message;
        /// <summary>The context object, or null.</summary>
        public readonly UnityEngine.Object Context;

        internal LogEntry(LogKind kind, string message, UnityEngine.Object context)
        {
            Kind = kind;
            Message = message;
            Context = context;
        }

        /// <inheritdoc />
        public override string ToString() => $"{Kind}: {Message}";
    }

    /// <summary>Every Debug.Log* call and every exception a message threw, in order, since the last <see cref="Clear"/>.</summary>
    public static class LogCapture
    {
        static readonly List<LogEntry> s_Entries = new List<LogEntry>();

        /// <summary>The captured entries.</summary>
        public static IReadOnlyList<LogEntry> Entries => s_Entries;

        /// <summary>Forgets every entry.</summary>
        public static void Clear() => s_Entries.Clear();

        internal static void Add(LogKind kind, object message, UnityEngine.Object context) =>
            s_Entries.Add(new LogEntry(kind, message?.ToString() ?? "Null", context));
    }
}
