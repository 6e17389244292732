using System;

namespace Touchdown.Cli
{
    /// <summary>The CLI's spelling of core enum values: kebab-case, as in the scenario format and the JSON output.</summary>
    internal static class Names
    {
        /// <summary>Every model, in the order they are drawn.</summary>
        public static readonly MotionModel[] Models = { MotionModel.FixedStep, MotionModel.Analytic, MotionModel.Paper };

        public static string Of(MotionModel model)
        {
            switch (model)
            {
                case MotionModel.FixedStep: return "fixed-step";
                case MotionModel.Analytic: return "analytic";
                default: return "paper";
            }
        }

        public static bool TryParseModel(string text, out MotionModel model)
        {
            foreach (MotionModel m in Models)
            {
                if (string.Equals(Of(m), text, StringComparison.Ordinal))
                {
                    model = m;
                    return true;
                }
            }
            model = MotionModel.FixedStep;
            return false;
        }

        public static string Of(LandingStatus status)
        {
            switch (status)
            {
                case LandingStatus.None: return "none";
                case LandingStatus.Landed: return "landed";
                case LandingStatus.NoLanding: return "no-landing";
                case LandingStatus.StartedInside: return "started-inside";
                case LandingStatus.Stationary: return "stationary";
                case LandingStatus.InvalidLaunch: return "invalid-launch";
                case LandingStatus.InvalidSettings: return "invalid-settings";
                case LandingStatus.UnsupportedProbe: return "unsupported-probe";
                case LandingStatus.LeftWorld: return "left-world";
                default: return "unknown";
            }
        }

        public static string Of(JumpPlanStatus status)
        {
            switch (status)
            {
                case JumpPlanStatus.Found: return "found";
                case JumpPlanStatus.Blocked: return "blocked";
                case JumpPlanStatus.Unreachable: return "unreachable";
                case JumpPlanStatus.InvalidLaunch: return "invalid-launch";
                case JumpPlanStatus.InvalidSettings: return "invalid-settings";
                case JumpPlanStatus.UnsupportedProbe: return "unsupported-probe";
                default: return "none";
            }
        }

        public static string Of(BounceStatus status)
        {
            switch (status)
            {
                case BounceStatus.MaxContacts: return "max-contacts";
                case BounceStatus.AtRest: return "at-rest";
                case BounceStatus.Sliding: return "sliding";
                case BounceStatus.TimeLimit: return "time-limit";
                case BounceStatus.BufferFull: return "buffer-full";
                case BounceStatus.StartedInside: return "started-inside";
                case BounceStatus.InvalidSettings: return "invalid-settings";
                case BounceStatus.InvalidLaunch: return "invalid-launch";
                case BounceStatus.UnsupportedProbe: return "unsupported-probe";
                case BounceStatus.LeftWorld: return "left-world";
                case BounceStatus.Stationary: return "stationary";
                default: return "none";
            }
        }

        public static string Of(CollisionDetection mode) => mode == CollisionDetection.Discrete ? "discrete" : "continuous";

        public static string Of(SurfaceKind surface)
        {
            switch (surface)
            {
                case SurfaceKind.Ground: return "ground";
                case SurfaceKind.Wall: return "wall";
                case SurfaceKind.Ceiling: return "ceiling";
                default: return "none";
            }
        }
    }
}
