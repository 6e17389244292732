using System.Globalization;
using System.IO;
using System.Xml.Linq;
using NUnit.Framework;
using SkiaSharp;

namespace Touchdown.Cli.Tests
{
    /// <summary>Checks a PNG the CLI wrote against the SVG it drew for the same command: size, and the colours it declares.</summary>
    internal static class PngCheck
    {
        static readonly XNamespace s_Svg = "http://www.w3.org/2000/svg";

        /// <summary>
        /// <paramref name="png"/> is a PNG of the SVG's width × height (one pixel per unit), its top-left pixel has the fill of
        /// the SVG's first, full-size background rectangle, and it is not one flat colour (something was drawn on it).
        /// </summary>
        public static void MatchesSvg(string png, string svgText)
        {
            byte[] bytes = File.ReadAllBytes(png);
            Assert.That(bytes.Length, Is.GreaterThan(8));
            Assert.That(new[] { bytes[0], bytes[1], bytes[2], bytes[3] }, Is.EqualTo(new byte[] { 0x89, 0x50, 0x4E, 0x47 }), "PNG signature");
            XElement root = XDocument.Parse(svgText).Root;
            int width = (int)System.Math.Ceiling(double.Parse((string)root.Attribute("width"), CultureInfo.InvariantCulture));
            int height = (int)System.Math.Ceiling(double.Parse((string)root.Attribute("height"), CultureInfo.InvariantCulture));
            using (SKBitmap bitmap = SKBitmap.Decode(bytes))
            {
                Assert.That(bitmap, Is.Not.Null, "decodes as an image");
                Assert.That(bitmap.Width, Is.EqualTo(width), "width: one pixel per SVG unit");
                Assert.That(bitmap.Height, Is.EqualTo(height), "height");
                string fill = (string)root.Element(s_Svg + "rect").Attribute("fill");
                SKColor background = SKColor.Parse(fill);
                SKColor corner = bitmap.GetPixel(2, 2);
                Assert.That(new[] { corner.Red, corner.Green, corner.Blue }, Is.EqualTo(new[] { background.Red, background.Green, background.Blue }),
                    "the background rectangle's fill " + fill);
                int differing = 0;
                for (int y = 0; y < height; y += 7)
                    for (int x = 0; x < width; x += 7)
                        if (bitmap.GetPixel(x, y) != corner) differing++;
                Assert.That(differing, Is.GreaterThan(100), "panels, terrain and arcs drawn over the background");
            }
        }
    }
}
