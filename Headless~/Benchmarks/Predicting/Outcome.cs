using System.Numerics;

namespace Touchdown.Benchmarks
{
    /// <summary>What one contender predicted for one launch (the ghost loop cannot build a <see cref="LandingResult"/>).</summary>
    public readonly struct Outcome
    {
        /// <summary>Creates an outcome.</summary>
        /// <param name="landed">True when a contact was found.</param>
        /// <param name="time">Seconds to the contact.</param>
        /// <param name="step">1-based step of the contact.</param>
        /// <param name="body">Probe centre at contact.</param>
        /// <param name="surfaceId">Surface hit.</param>
        /// <param name="casts">Casts the predictor says it issued.</param>
        public Outcome(bool landed, float time, int step, Vector2 body, int surfaceId, int casts)
        {
            Landed = landed;
            Time = time;
            Step = step;
            Body = body;
            SurfaceId = surfaceId;
            Casts = casts;
        }

        /// <summary>True when a contact was found.</summary>
        public bool Landed { get; }

        /// <summary>Seconds from the launch to the contact.</summary>
        public float Time { get; }

        /// <summary>1-based step holding the contact (the physics step for the fixed-step model and the ghost loop).</summary>
        public int Step { get; }

        /// <summary>Probe centre at contact (world units).</summary>
        public Vector2 Body { get; }

        /// <summary>Surface id hit; 0 for none.</summary>
        public int SurfaceId { get; }

        /// <summary>Casts the predictor reports.</summary>
        public int Casts { get; }

        /// <summary>Converts a solver result.</summary>
        /// <param name="r">The result.</param>
        /// <returns>The outcome.</returns>
        public static Outcome From(in LandingResult r) => new Outcome(r.HasLanded, r.Time, r.Step, r.CenterOfMass, r.SurfaceId, r.CastCount);
    }
}
