using System.IO;
using System.Text;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>Scenario files as editors save them: byte-order marks, UTF-16 and UTF-32, CRLF line ends, comments.</summary>
    public sealed class EncodingTests
    {
        static string Example => File.ReadAllText(TempFiles.Example("flat-ground.json"));

        static string Predict(byte[] bytes)
        {
            string file = TempFiles.Write("");
            File.WriteAllBytes(file, bytes);
            CliRun run = CliRun.Of("predict", file);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            return run.Json.GetProperty("results").GetRawText();
        }

        static string Expected => Predict(new UTF8Encoding(false).GetBytes(Example));

        static byte[] WithMark(Encoding encoding, string text)
        {
            byte[] mark = encoding.GetPreamble(), body = encoding.GetBytes(text), all = new byte[mark.Length + body.Length];
            mark.CopyTo(all, 0);
            body.CopyTo(all, mark.Length);
            return all;
        }

        [Test]
        public void Predict_Utf8WithMark_SameResults() => Assert.That(Predict(WithMark(new UTF8Encoding(true), Example)), Is.EqualTo(Expected));

        [Test]
        public void Predict_Utf16LittleEndian_SameResults() => Assert.That(Predict(WithMark(new UnicodeEncoding(false, true), Example)), Is.EqualTo(Expected));

        [Test]
        public void Predict_Utf16BigEndian_SameResults() => Assert.That(Predict(WithMark(new UnicodeEncoding(true, true), Example)), Is.EqualTo(Expected));

        [Test]
        public void Predict_Utf32_SameResults() => Assert.That(Predict(WithMark(new UTF32Encoding(false, true), Example)), Is.EqualTo(Expected));

        [Test]
        public void Predict_CrlfAndComments_SameResults()
        {
            string text = "// a scenario file with comments\r\n" + Example.Replace("\r\n", "\n").Replace("\n", " /* end of line */\r\n");

            Assert.That(Predict(new UTF8Encoding(false).GetBytes(text)), Is.EqualTo(Expected));
        }

        [Test]
        public void Predict_InvalidUtf8_OneLineNamingTheFile()
        {
            byte[] bytes = new UTF8Encoding(false).GetBytes(Example);
            bytes[10] = 0xC3; // a lead byte followed by an ASCII byte: not UTF-8
            string file = TempFiles.Write("");
            File.WriteAllBytes(file, bytes);

            CliRun run = CliRun.Of("predict", file);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, file, "UTF-8");
        }
    }
}
