using System;
using System.IO;

namespace Touchdown.Cli
{
    /// <summary>Opens the scenarios a command works on: a file, standard input (<c>-</c>), or a built-in scene when no file is given.</summary>
    internal static class ScenarioSource
    {
        /// <summary>What the output calls the built-in scene of <c>predict</c> and <c>draw</c>.</summary>
        public const string DemoName = "(built-in demo)";

        /// <summary>The file argument that means standard input.</summary>
        public const string StandardInput = "-";

        /// <summary>What messages and output call standard input.</summary>
        public const string StandardInputName = "(standard input)";

        /// <summary>Opens <paramref name="file"/>; throws <see cref="InputException"/> when it is unusable as a whole.</summary>
        /// <param name="file">A path, <c>-</c> for <paramref name="stdin"/>, or null for the built-in scene.</param>
        /// <param name="stdin">Standard input.</param>
        /// <param name="builtIn">The built-in scenario file (JSON text), used when <paramref name="file"/> is null.</param>
        /// <param name="builtInName">What the output calls it.</param>
        public static ScenarioFile Open(string file, Stream stdin, string builtIn, string builtInName)
        {
            if (file == null) return ScenarioFile.FromText(builtIn, builtInName);
            if (file == StandardInput) return ScenarioFile.FromBytes(ReadAll(stdin ?? Stream.Null, StandardInputName), StandardInputName);
            if (file.Length == 0) throw new InputException("\"\"", "the scenario file name is empty");
            if (Directory.Exists(file)) throw new InputException(file, "is a folder, not a scenario file");
            byte[] bytes;
            try
            {
                var info = new FileInfo(file);
                if (info.Exists && info.Length > ScenarioFile.MaxBytes) throw TooLarge(file);
                bytes = File.ReadAllBytes(file);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
            {
                throw new InputException(file, "cannot read the scenario file (" + Reason(e) + ")");
            }
            return ScenarioFile.FromBytes(bytes, file);
        }

        static byte[] ReadAll(Stream stream, string source)
        {
            using (var copy = new MemoryStream())
            {
                var buffer = new byte[81920];
                int read;
                while ((read = stream.Read(buffer, 0, buffer.Length)) > 0)
                {
                    copy.Write(buffer, 0, read);
                    if (copy.Length > ScenarioFile.MaxBytes) throw TooLarge(source);
                }
                return copy.ToArray();
            }
        }

        static InputException TooLarge(string source) =>
            new InputException(source, "larger than " + (ScenarioFile.MaxBytes >> 20) + " MiB, the most a scenario file may hold (split it into several files)");

        static string Reason(Exception e)
        {
            if (e is FileNotFoundException) return "no such file";
            if (e is DirectoryNotFoundException) return "no such folder";
            if (e is UnauthorizedAccessException) return "permission denied";
            if (e is PathTooLongException) return "the path is too long";
            return e.Message.Replace('\n', ' ');
        }
    }
}
