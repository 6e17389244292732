using System;
using System.IO;
using SkiaSharp;
using Svg.Skia;

namespace Touchdown.Cli
{
    /// <summary>Turns SVG into PNG in-process with Svg.Skia (SkiaSharp), at one pixel per SVG unit; no external program.</summary>
    internal static class Rasterizer
    {
        /// <summary>Draws <paramref name="svg"/> and writes it to <paramref name="output"/> as PNG.</summary>
        /// <exception cref="InputException">The file cannot be written, or the SVG cannot be drawn.</exception>
        public static void WritePng(string svg, string output)
        {
            byte[] png = Encode(svg);
            FigureOutput.WriteBytes(output, png);
        }

        /// <summary>The PNG bytes of <paramref name="svg"/>.</summary>
        public static byte[] Encode(string svg)
        {
            using (var document = new SKSvg())
            {
                SKPicture picture = document.FromSvg(svg);
                if (picture == null)
                    throw new InputException("--out", "the picture could not be drawn as PNG (write an .svg file instead)");
                SKRect bounds = picture.CullRect;
                int width = (int)Math.Ceiling(bounds.Width), height = (int)Math.Ceiling(bounds.Height);
                if (width <= 0 || height <= 0 || (long)width * height > k_MaxPixels)
                    throw new InputException("--out", "the picture is " + width + " \u00d7 " + height + " px, too large for PNG (write an .svg file instead)");
                using (var bitmap = new SKBitmap(width, height))
                using (var canvas = new SKCanvas(bitmap))
                {
                    canvas.Clear(SKColors.White);
                    canvas.DrawPicture(picture);
                    canvas.Flush();
                    using (SKData data = bitmap.Encode(SKEncodedImageFormat.Png, 100))
                        return data.ToArray();
                }
            }
        }

        /// <summary>Largest PNG drawn (pixels): about 400 MB of memory at 4 bytes a pixel.</summary>
        const long k_MaxPixels = 100_000_000;
    }
}
