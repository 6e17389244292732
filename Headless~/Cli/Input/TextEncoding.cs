using System;
using System.Text;

namespace Touchdown.Cli
{
    /// <summary>
    /// A scenario file's bytes as UTF-8 without a byte-order mark. UTF-8 is taken with or without a mark; UTF-16 and UTF-32
    /// need their mark (as editors write them). Bytes that are not valid text in that encoding are reported, not replaced.
    /// </summary>
    internal static class TextEncoding
    {
        public static byte[] ToUtf8(byte[] bytes, string source)
        {
            Encoding encoding = FromMark(bytes, out int mark);
            if (encoding == null)
            {
                if (!System.Text.Unicode.Utf8.IsValid(bytes.AsSpan(mark)))
                    throw new InputException(source, "not UTF-8 text (save the file as UTF-8)");
                return mark == 0 ? bytes : bytes.AsSpan(mark).ToArray();
            }
            try
            {
                string text = encoding.GetString(bytes, mark, bytes.Length - mark);
                return Encoding.UTF8.GetBytes(text);
            }
            catch (DecoderFallbackException)
            {
                throw new InputException(source, "not valid " + encoding.WebName.ToUpperInvariant() + " text (save the file as UTF-8)");
            }
        }

        /// <summary>The encoding a byte-order mark names (null for UTF-8 or no mark) and the mark's length.</summary>
        static Encoding FromMark(byte[] b, out int length)
        {
            length = 0;
            if (b.Length >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF)
            {
                length = 3;
                return null;
            }
            if (b.Length >= 4 && b[0] == 0xFF && b[1] == 0xFE && b[2] == 0 && b[3] == 0)
            {
                length = 4;
                return new UTF32Encoding(false, true, true);
            }
            if (b.Length >= 4 && b[0] == 0 && b[1] == 0 && b[2] == 0xFE && b[3] == 0xFF)
            {
                length = 4;
                return new UTF32Encoding(true, true, true);
            }
            if (b.Length >= 2 && b[0] == 0xFF && b[1] == 0xFE)
            {
                length = 2;
                return new UnicodeEncoding(false, true, true);
            }
            if (b.Length >= 2 && b[0] == 0xFE && b[1] == 0xFF)
            {
                length = 2;
                return new UnicodeEncoding(true, true, true);
            }
            return null;
        }
    }
}
