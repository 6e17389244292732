using System;
using System.Globalization;
using System.Text;
using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>A minimal SVG writer in world units: y up, a view box chosen by the caller, strokes in screen pixels.</summary>
    public sealed class Svg
    {
        readonly StringBuilder m_Body = new StringBuilder();
        readonly Rect m_View;
        readonly float m_Scale;

        /// <summary>A picture of <paramref name="view"/> (world units) at <paramref name="pixelsPerUnit"/>.</summary>
        public Svg(Rect view, float pixelsPerUnit)
        {
            m_View = view;
            m_Scale = pixelsPerUnit;
        }

        /// <summary>Width in pixels.</summary>
        public int Width => (int)Math.Ceiling(m_View.Width * m_Scale);

        /// <summary>Height in pixels.</summary>
        public int Height => (int)Math.Ceiling(m_View.Height * m_Scale);

        /// <summary>The content as a nested, clipped SVG placed at (x, y) pixels inside a larger one.</summary>
        public string Group(float x, float y) => $"<svg x=\"{F(x)}\" y=\"{F(y)}\" width=\"{Width}\" height=\"{Height}\" overflow=\"hidden\">{m_Body}</svg>";

        /// <summary>A complete SVG document.</summary>
        public string Document(Color background) =>
            $"<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{Width}\" height=\"{Height}\"><rect width=\"100%\" height=\"100%\" fill=\"{Hex(background)}\"/>{m_Body}</svg>";

        /// <summary>A polyline (open) in world units.</summary>
        public void Polyline(Vector3[] points, Color color, float widthPixels)
        {
            var sb = new StringBuilder();
            foreach (Vector3 p in points)
                sb.Append(F(X(p.x))).Append(',').Append(F(Y(p.y))).Append(' ');
            m_Body.Append($"<polyline points=\"{sb}\" fill=\"none\" stroke=\"{Hex(color)}\" stroke-opacity=\"{F(color.a)}\" stroke-width=\"{F(widthPixels)}\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>");
        }

        /// <summary>A line segment.</summary>
        public void Line(Vector3 a, Vector3 b, Color color, float widthPixels) => Polyline(new[] { a, b }, color, widthPixels);

        /// <summary>A filled polygon.</summary>
        public void Polygon(Vector3[] points, Color color)
        {
            var sb = new StringBuilder();
            foreach (Vector3 p in points)
                sb.Append(F(X(p.x))).Append(',').Append(F(Y(p.y))).Append(' ');
            m_Body.Append($"<polygon points=\"{sb}\" fill=\"{Hex(color)}\" fill-opacity=\"{F(color.a)}\" stroke=\"{Hex(color)}\" stroke-width=\"0.6\"/>");
        }

        /// <summary>A circle outline, radius in world units.</summary>
        public void Circle(Vector3 centre, float radius, Color color, float widthPixels) =>
            m_Body.Append($"<circle cx=\"{F(X(centre.x))}\" cy=\"{F(Y(centre.y))}\" r=\"{F(radius * m_Scale)}\" fill=\"none\" stroke=\"{Hex(color)}\" stroke-width=\"{F(widthPixels)}\"/>");

        /// <summary>Text at a world point.</summary>
        public void Text(Vector3 at, string text, Color color, float sizePixels) =>
            m_Body.Append($"<text x=\"{F(X(at.x))}\" y=\"{F(Y(at.y))}\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"{F(sizePixels)}\" fill=\"{Hex(color)}\">{System.Security.SecurityElement.Escape(text)}</text>");

        float X(float x) => (x - m_View.X) * m_Scale;

        float Y(float y) => (m_View.Y + m_View.Height - y) * m_Scale;

        static string F(float v) => v.ToString("0.##", CultureInfo.InvariantCulture);

        static string Hex(Color c) =>
            $"#{(int)(Clamp(c.r) * 255):x2}{(int)(Clamp(c.g) * 255):x2}{(int)(Clamp(c.b) * 255):x2}";

        static float Clamp(float v) => v < 0f ? 0f : v > 1f ? 1f : v;
    }

    /// <summary>An axis-aligned rectangle in world units (x, y = bottom left).</summary>
    public readonly struct Rect
    {
        /// <summary>Left.</summary>
        public readonly float X;
        /// <summary>Bottom.</summary>
        public readonly float Y;
        /// <summary>Width.</summary>
        public readonly float Width;
        /// <summary>Height.</summary>
        public readonly float Height;

        /// <summary>A rectangle.</summary>
        public Rect(float x, float y, float width, float height)
        {
            X = x;
            Y = y;
            Width = width;
            Height = height;
        }
    }
}
