namespace Touchdown.Tests.Headless
{
    /// <summary>Where the body of a <see cref="LandingMatchesEngineTests"/> case lands.</summary>
    public enum LandingSurface
    {
        /// <summary>A flat box.</summary>
        Flat,
        /// <summary>A box turned 20°.</summary>
        Slope,
        /// <summary>A one-way platform, dropped onto.</summary>
        OneWayFromAbove,
        /// <summary>A one-way platform, jumped up through and landed on.</summary>
        OneWayFromBelow,
        /// <summary>Flat ground under a trigger that must be ignored.</summary>
        TriggerAbove,
        /// <summary>Flat ground; the body carries a large trigger and a second collider of its own.</summary>
        OwnColliders,
    }
}
