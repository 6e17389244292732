using System.Numerics;

namespace Touchdown.Samples.LandingLegs.Animation
{
    /// <summary>
    /// Foot targets for a coming landing, from <see cref="LandingFootPlacement.Place"/>. Check <see cref="Status"/>: when it is not
    /// <see cref="LandingFeetStatus.Placed"/> the feet are a harmless fallback and <see cref="Weight"/> is 0. Always finite.
    /// </summary>
    public readonly struct LandingFeet
    {
        /// <summary>What happened; see <see cref="LandingFeetStatus"/>.</summary>
        public readonly LandingFeetStatus Status;

        /// <summary>The foot on the −<see cref="Tangent"/> side of the contact (world −X on ground facing +Y).</summary>
        public readonly FootTarget Left;

        /// <summary>The foot on the +<see cref="Tangent"/> side of the contact (world +X on ground facing +Y).</summary>
        public readonly FootTarget Right;

        /// <summary>IK blend weight in [0, 1] for the contact's time to land (<see cref="LandingFootSettings.BlendWeight"/>).</summary>
        public readonly float Weight;

        /// <summary>Unit landing normal used (the contact's normal, normalized).</summary>
        public readonly Vector2 Normal;

        /// <summary>Unit surface tangent the feet are spread along: the normal turned clockwise by 90°, (n.y, −n.x).</summary>
        public readonly Vector2 Tangent;

        /// <summary>Unit direction the probes cast against ("up" of the probes): −gravity, or the normal (see <see cref="FootProbeAxis"/>).</summary>
        public readonly Vector2 ProbeUp;

        /// <summary>Approach speed into the surface at touchdown (world units per second, ≥ 0); feed it to <see cref="LandingFootSettings.CrouchDepth"/>.</summary>
        public readonly float NormalImpactSpeed;

        /// <summary>Creates a result (the placement is the normal source; this exists for tests and for callers that blend results).</summary>
        /// <param name="status">What happened.</param>
        /// <param name="left">The −tangent foot.</param>
        /// <param name="right">The +tangent foot.</param>
        /// <param name="weight">IK blend weight in [0, 1].</param>
        /// <param name="normal">Unit landing normal.</param>
        /// <param name="tangent">Unit tangent.</param>
        /// <param name="probeUp">Unit direction opposite to the probes.</param>
        /// <param name="normalImpactSpeed">Approach speed along the normal (world units per second).</param>
        public LandingFeet(
            LandingFeetStatus status, FootTarget left, FootTarget right, float weight,
            Vector2 normal, Vector2 tangent, Vector2 probeUp, float normalImpactSpeed)
        {
            Status = status;
            Left = left;
            Right = right;
            Weight = weight;
            Normal = normal;
            Tangent = tangent;
            ProbeUp = probeUp;
            NormalImpactSpeed = normalImpactSpeed;
        }

        /// <summary>True when <see cref="Status"/> is <see cref="LandingFeetStatus.Placed"/>.</summary>
        public bool IsPlaced => Status == LandingFeetStatus.Placed;
    }
}
