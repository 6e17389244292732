using System;

namespace Touchdown.Cli
{
    /// <summary>The text of the core's <see cref="ArgumentException"/> for bad geometry, without .NET's "(Parameter 'x')" tail, as the middle of a message line.</summary>
    internal static class CoreMessage
    {
        public static string Of(ArgumentException e)
        {
            string message = e.Message.Replace('\n', ' ');
            string tail = e.ParamName != null ? " (Parameter '" + e.ParamName + "')" : null;
            if (tail != null && message.EndsWith(tail, StringComparison.Ordinal))
                message = message.Substring(0, message.Length - tail.Length);
            message = message.TrimEnd('.');
            return message.Length > 1 && char.IsUpper(message[0]) && !char.IsUpper(message[1])
                ? char.ToLowerInvariant(message[0]) + message.Substring(1) : message;
        }
    }
}
