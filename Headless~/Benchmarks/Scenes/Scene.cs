using System;
using System.Numerics;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// One piece of geometry held twice: as a <see cref="ReferenceWorld"/> (what Touchdown and the ghost loop cast against)
    /// and as double-precision segments (what the independent ground truth in <see cref="TruthTerrain"/> intersects).
    /// Both are filled from the same input coordinates; nothing of the truth side calls the package's casting code.
    /// </summary>
    public sealed class Scene
    {
        /// <summary>The geometry as the package sees it.</summary>
        public readonly ReferenceWorld World = new ReferenceWorld();

        /// <summary>The same geometry as plain segments for the ground truth.</summary>
        public readonly TruthTerrain Truth = new TruthTerrain();

        /// <summary>Adds a two-sided edge chain to both views.</summary>
        /// <param name="points">At least two points (world units).</param>
        public void AddEdgeChain(ReadOnlySpan<Vector2> points)
        {
            int id = World.AddEdgeChain(points);
            for (int i = 0; i + 1 < points.Length; i++)
                Truth.Add(points[i], points[i + 1], id);
        }

        /// <summary>Adds a solid axis-aligned box; the truth gets its four sides and its interior.</summary>
        /// <param name="center">Centre (world units).</param>
        /// <param name="size">Full width and height (world units).</param>
        public void AddBox(Vector2 center, Vector2 size)
        {
            int id = World.AddBox(center, size, 0f);
            Vector2 h = 0.5f * size;
            var a = new Vector2(center.X - h.X, center.Y - h.Y);
            var b = new Vector2(center.X + h.X, center.Y - h.Y);
            var c = new Vector2(center.X + h.X, center.Y + h.Y);
            var d = new Vector2(center.X - h.X, center.Y + h.Y);
            Truth.Add(a, b, id);
            Truth.Add(b, c, id);
            Truth.Add(c, d, id);
            Truth.Add(d, a, id);
            Truth.AddSolidBox(a, c, id);
        }

        /// <summary>Builds both indexes, so no measurement pays for it.</summary>
        public void Seal()
        {
            World.BuildIndex();
            Truth.Seal();
        }
    }
}
