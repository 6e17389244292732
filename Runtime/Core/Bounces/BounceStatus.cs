namespace Touchdown
{
    /// <summary>Why a contact sequence (<c>LandingSolver.PredictBounces</c>) stopped. Every value is documented in <c>Documentation~/how-it-works.md</c>.</summary>
    public enum BounceStatus
    {
        /// <summary>No sequence has been computed (the value of <c>default(BounceResult)</c>).</summary>
        None = 0,

        /// <summary><see cref="PredictionSettings.MaxContacts"/> contacts were found; the body was still bouncing after the last.</summary>
        MaxContacts = 1,

        /// <summary>The last contact did not bounce (approach speed at or below the threshold, or no restitution) and friction stopped the body on the surface.</summary>
        AtRest = 2,

        /// <summary>The last contact did not bounce and the body keeps moving along the surface (<see cref="BounceContact.VelocityAfter"/>); sliding is not followed.</summary>
        Sliding = 3,

        /// <summary>The time or step limit of <see cref="PredictionSettings"/> ran out in flight after the contacts found (possibly none).</summary>
        TimeLimit = 4,

        /// <summary>The contact buffer was full before the sequence ended (see <see cref="BounceResult.Truncated"/>).</summary>
        BufferFull = 5,

        /// <summary>The body starts touching a surface it moves into (no flight to follow); no contact is written.</summary>
        StartedInside = 6,

        /// <summary>The settings (prediction or bounce) are invalid. Nothing was cast.</summary>
        InvalidSettings = 7,

        /// <summary>The launch state is invalid (see <see cref="LandingStatus.InvalidLaunch"/>). Nothing was cast.</summary>
        InvalidLaunch = 8,

        /// <summary>The caster cannot sweep its probe (see <see cref="LandingStatus.UnsupportedProbe"/>).</summary>
        UnsupportedProbe = 9,

        /// <summary>The path left the representable world before the sequence ended.</summary>
        LeftWorld = 10,

        /// <summary>Velocity and gravity are zero: the body never moves.</summary>
        Stationary = 11,
    }
}
