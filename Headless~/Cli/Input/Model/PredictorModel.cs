using System.Text.Json.Serialization;

namespace Touchdown.Cli
{
    /// <summary>A scenario's <c>predictor</c> settings as written.</summary>
    internal sealed class PredictorModel
    {
        /// <summary>Sampling step Δt of the analytic and paper models (seconds).</summary>
        [JsonRequired] public float TimeStep { get; set; }

        [JsonRequired] public int MaxSteps { get; set; }

        /// <summary>Longest flight searched (seconds); only maxSteps limits the search when null.</summary>
        public float? MaxTime { get; set; }

        /// <summary>Contacts to follow past the first (0, the default, stops at the first contact).</summary>
        public int? Bounces { get; set; }
    }
}
