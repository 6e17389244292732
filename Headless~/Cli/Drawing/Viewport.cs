using System;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Maps world coordinates (y up) onto a pixel rectangle (y down) with one uniform scale, so angles and normals
    /// look as they are. The world window is widened along one axis to fill the rectangle.
    /// </summary>
    internal sealed class Viewport
    {
        public Viewport(WorldBox world, double left, double top, double width, double height)
        {
            Left = left;
            Top = top;
            Width = width;
            Height = height;
            double w = Math.Max(world.Width, 1e-6), h = Math.Max(world.Height, 1e-6);
            Scale = Math.Min(width / w, height / h);
            double cx = (world.MinX + world.MaxX) / 2, cy = (world.MinY + world.MaxY) / 2;
            MinX = cx - width / Scale / 2;
            MaxX = cx + width / Scale / 2;
            MinY = cy - height / Scale / 2;
            MaxY = cy + height / Scale / 2;
        }

        public double Left { get; }
        public double Top { get; }
        public double Width { get; }
        public double Height { get; }

        /// <summary>Pixels per world unit.</summary>
        public double Scale { get; }

        public double MinX { get; }
        public double MaxX { get; }
        public double MinY { get; }
        public double MaxY { get; }

        public Vector2 ToPixel(Vector2 world) => new Vector2(PixelX(world.X), PixelY(world.Y));

        public float PixelX(double x) => (float)(Left + (x - MinX) * Scale);

        public float PixelY(double y) => (float)(Top + (MaxY - y) * Scale);

        /// <summary>A world direction as a unit pixel direction (y flipped).</summary>
        public static Vector2 Direction(Vector2 world)
        {
            var d = new Vector2(world.X, -world.Y);
            float length = d.Length();
            return length > 0 ? d / length : Vector2.Zero;
        }

        /// <summary>True when a pixel point lies in the rectangle (or within 20 px of it).</summary>
        public bool Contains(Vector2 pixel) =>
            pixel.X >= Left - 20 && pixel.X <= Left + Width + 20 && pixel.Y >= Top - 20 && pixel.Y <= Top + Height + 20;

        /// <summary>Keeps a pixel point at least <paramref name="margin"/> inside the rectangle.</summary>
        public Vector2 Clamp(Vector2 pixel, float margin) => new Vector2(
            (float)Math.Min(Math.Max(pixel.X, Left + margin), Left + Width - margin),
            (float)Math.Min(Math.Max(pixel.Y, Top + margin), Top + Height - margin));
    }
}
