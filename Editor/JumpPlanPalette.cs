using Touchdown.Display;

namespace Touchdown.Editor
{
    // Colours of the jump-plan preview, beside the landing palette (ArcPalette): a sky blue for the target and the planned arc,
    // a crimson for an arc that something blocks. An arc that cannot reach the target uses the landing palette's no-landing grey.
    internal static class JumpPlanPalette
    {
        public static readonly DisplayColor Planned = new DisplayColor(0.30f, 0.65f, 1.00f, 1f);
        public static readonly DisplayColor Blocked = new DisplayColor(0.90f, 0.20f, 0.35f, 1f);
    }
}
