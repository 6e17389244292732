using System.Collections.Generic;
using System.Numerics;
using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>
    /// One element of a scenario file's <c>scenarios</c> array as written (field names camelCase, see
    /// Documentation~/scenario-format.md and Headless~/Scenarios/scenario.schema.json). Optional fields are null when absent;
    /// <see cref="ScenarioBuilder"/> checks the values and fills the defaults from the core.
    /// </summary>
    internal sealed class ScenarioModel
    {
        [JsonRequired] public string Name { get; set; }
        public string Description { get; set; }

        /// <summary>World gravity (world units per second²).</summary>
        [JsonRequired] public Vector2 Gravity { get; set; }

        /// <summary>Physics step of the fixed-step model (seconds).</summary>
        [JsonRequired] public float FixedDeltaTime { get; set; }

        [JsonRequired] public BodyModel Body { get; set; }
        [JsonRequired] public List<TerrainModel> Terrain { get; set; }
        [JsonRequired] public PredictorModel Predictor { get; set; }

        /// <summary>The point <c>plan</c> aims at and what it holds fixed; other commands ignore it.</summary>
        public TargetModel Target { get; set; }

        /// <summary>Contact skin (world units); the core's default when null.</summary>
        public float? ContactOffset { get; set; }

        /// <summary>Per-step speed cap (world units per second); the core's default when null.</summary>
        public float? MaxTranslationSpeed { get; set; }

        /// <summary>Steepest ground (degrees from up); the core's default when null.</summary>
        public float? MaxGroundAngle { get; set; }
    }
}
