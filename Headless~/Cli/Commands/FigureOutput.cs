using System;
using System.IO;
using System.Text;

namespace Touchdown.Cli
{
    /// <summary>Where a drawn figure goes: stdout, an SVG file or a PNG file; shared by draw and legs.</summary>
    internal static class FigureOutput
    {
        /// <summary>
        /// Checks <c>--out</c> before any work is done: null (stdout) or a file name ending in .svg or .png that is not a folder.
        /// Returns true when the figure is to be a PNG.
        /// </summary>
        public static bool Check(string output)
        {
            if (output == null) return false;
            string at = "--out " + output;
            if (output.Length == 0)
                throw new InputException("--out", "the file name is empty (give one ending in .svg or .png, or leave --out out for SVG on stdout)");
            if (Directory.Exists(output) || output.EndsWith("/", StringComparison.Ordinal) || output.EndsWith("\\", StringComparison.Ordinal))
                throw new InputException(at, "is a folder; give a file name ending in .svg or .png");
            string extension = Path.GetExtension(output).ToLowerInvariant();
            if (extension == ".png") return true;
            if (extension == ".svg") return false;
            throw new InputException(at, (extension.Length == 0 ? "has no extension" : "unknown picture type \"" + extension + "\"")
                + " (expected a file name ending in .svg or .png)");
        }

        /// <summary>Refuses to draw more than <see cref="FigureWriter.MaxPanels"/> scenarios in one <c>legs</c> figure.</summary>
        public static void CheckCount(ScenarioFile file)
        {
            if (file.Count > FigureWriter.MaxPanels)
                throw new InputException(file.Source, "holds " + file.Count + " scenarios; a legs figure shows at most " + FigureWriter.MaxPanels
                    + " (split the file)");
        }

        /// <summary>Writes <paramref name="svg"/> and, for a file, one confirmation line on <paramref name="stdout"/>.</summary>
        /// <param name="svg">The figure.</param>
        /// <param name="output">The file (checked by <see cref="Check"/>), or null for stdout.</param>
        /// <param name="count">Scenarios drawn, for the confirmation line.</param>
        /// <param name="stdout">Standard output.</param>
        public static void Write(string svg, string output, int count, TextWriter stdout) => Write(svg, output, count, count, stdout);

        /// <summary>As <see cref="Write(string, string, int, TextWriter)"/> when only <paramref name="drawn"/> of <paramref name="total"/> scenarios are drawn.</summary>
        public static void Write(string svg, string output, int drawn, int total, TextWriter stdout)
        {
            if (output == null)
            {
                stdout.Write(svg);
                return;
            }
            if (Check(output))
                Rasterizer.WritePng(svg, output);
            else
                WriteBytes(output, new UTF8Encoding(false).GetBytes(svg));
            stdout.WriteLine(output + ": drew " + (drawn < total ? drawn + " of " : "") + total + (total == 1 ? " scenario" : " scenarios"));
        }

        /// <summary>Writes <paramref name="bytes"/> to <paramref name="output"/>, turning a failure into one plain line.</summary>
        public static void WriteBytes(string output, byte[] bytes)
        {
            try
            {
                File.WriteAllBytes(output, bytes);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
            {
                throw new InputException("--out " + output, "cannot write the file (" + Reason(e) + ")");
            }
        }

        static string Reason(Exception e)
        {
            if (e is DirectoryNotFoundException) return "no such folder";
            if (e is UnauthorizedAccessException) return "permission denied";
            if (e is PathTooLongException) return "the path is too long";
            return e.Message.Replace('\n', ' ');
        }
    }
}
