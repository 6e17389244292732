using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>One validated scene of a scenario file (see Documentation~/scenario-format.md for every field).</summary>
    internal sealed class Scenario
    {
        /// <summary>Position in the file's <c>scenarios</c> array.</summary>
        public int Index;

        public string Name;
        public string Description;

        /// <summary>World gravity (world units per second²).</summary>
        public Vector2 Gravity;

        /// <summary>Physics step of the fixed-step model (seconds).</summary>
        public float FixedDeltaTime;

        public BodySpec Body;
        public List<TerrainSpec> Terrain = new List<TerrainSpec>();

        /// <summary>Sampling step Δt of the analytic and paper models (seconds): <c>predictor.timeStep</c>.</summary>
        public float TimeStep;

        /// <summary><c>predictor.maxSteps</c>.</summary>
        public int MaxSteps;

        /// <summary><c>predictor.maxTime</c> (seconds); <see cref="PredictionLimits.MaxPredictionTime"/> when absent, so only maxSteps limits the search.</summary>
        public float MaxTime;

        /// <summary><c>predictor.bounces</c>: contacts followed past the first (0 = the first contact only).</summary>
        public int Bounces;

        /// <summary>The plan's target, or null when the scenario has none.</summary>
        public PlanTarget Target;

        /// <summary>Contact skin (world units).</summary>
        public float ContactOffset;

        /// <summary>Per-step speed cap of the fixed-step model (world units per second).</summary>
        public float MaxTranslationSpeed;

        /// <summary>Steepest ground, in degrees from up.</summary>
        public float MaxGroundAngle;
    }
}
