using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// Checks what an error line must carry, not its wording: the subject it starts with (a file, an option, a command),
    /// then the facts a user acts on (the JSON path, the field, the value given, the range or choices expected), in order.
    /// Rephrasing a message keeps these tests green; dropping the path or the bad value fails them.
    /// </summary>
    internal static class ErrorLine
    {
        /// <summary>Asserts that <paramref name="line"/> starts with <paramref name="subject"/> and a colon and names every fact, in order.</summary>
        public static void Names(string line, string subject, params string[] facts)
        {
            Assert.That(line, Does.StartWith(subject + ":"), "the line names what is wrong first");
            int from = subject.Length;
            foreach (string fact in facts)
            {
                int at = line.IndexOf(fact, from, System.StringComparison.Ordinal);
                Assert.That(at, Is.GreaterThanOrEqualTo(0), "'" + fact + "' after position " + from + " in: " + line);
                from = at + fact.Length;
            }
        }

        /// <summary>Asserts that <paramref name="lines"/> is exactly one line, which names the subject and the facts.</summary>
        public static void Only(string[] lines, string subject, params string[] facts)
        {
            Assert.That(lines, Has.Length.EqualTo(1), string.Join("\n", lines));
            Names(lines[0], subject, facts);
        }
    }
}
