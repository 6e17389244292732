using System.Numerics;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>A body's <c>shape</c> as written: its <c>type</c> says which of the other fields it takes.</summary>
    internal sealed class ShapeModel
    {
        /// <summary>point, circle, box or capsule.</summary>
        [JsonRequired] public string Type { get; set; }

        /// <summary>Circle radius (world units).</summary>
        public float? Radius { get; set; }

        /// <summary>Box or capsule width and height (world units).</summary>
        public Vector2? Size { get; set; }
    }
}
