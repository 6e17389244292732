using System.Numerics;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>A scenario's <c>target</c> as written: the point <c>plan</c> lands on, and at most one quantity held fixed.</summary>
    internal sealed class TargetModel
    {
        /// <summary>The point on a surface the body should first touch (world units).</summary>
        [JsonRequired] public Vector2 Point { get; set; }

        /// <summary>Launch speed (world units per second), angle free.</summary>
        public float? Speed { get; set; }

        /// <summary>Flight time from launch to touch (seconds).</summary>
        public float? Time { get; set; }

        /// <summary>Apex height above the launch, against gravity (world units).</summary>
        public float? ApexHeight { get; set; }

        /// <summary>"low" (default) or "high": which root a fixed speed takes.</summary>
        public string Arc { get; set; }
    }
}
