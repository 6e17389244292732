using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Draws what a plan adds to a panel: the target (a crosshair in a ring) and, for a blocked plan, the part of the arc
    /// the obstacle cuts off (red dashes from the blocking contact on, a red cross at the contact).
    /// </summary>
    internal static class PlanPainter
    {
        const string k_Blocked = "#c0122c";

        public static void Paint(Svg svg, Viewport view, Scenario scenario, List<ModelRun> runs)
        {
            if (scenario.Target == null) return;
            foreach (ModelRun run in runs)
            {
                if (run.BlockedPath == null || run.BlockedPath.Length < 2) continue;
                foreach (Vector2[] piece in ViewClip.Polyline(view, run.BlockedPath, false))
                    svg.Poly(piece, piece.Length, false, "fill=\"none\" stroke=\"" + k_Blocked + "\" stroke-width=\"1.6\" stroke-dasharray=\"3 3\"");
                Vector2 at = view.ToPixel(run.Result.Point);
                svg.Line(at + new Vector2(-6, -6), at + new Vector2(6, 6), "stroke=\"" + k_Blocked + "\" stroke-width=\"2.4\"");
                svg.Line(at + new Vector2(-6, 6), at + new Vector2(6, -6), "stroke=\"" + k_Blocked + "\" stroke-width=\"2.4\"");
            }
            Vector2 t = view.ToPixel(scenario.Target.Point);
            svg.Circle(t, 9, "fill=\"none\" stroke=\"#111\" stroke-width=\"1.6\"");
            svg.Line(t + new Vector2(-14, 0), t + new Vector2(14, 0), "stroke=\"#111\" stroke-width=\"1.2\"");
            svg.Line(t + new Vector2(0, -14), t + new Vector2(0, 14), "stroke=\"#111\" stroke-width=\"1.2\"");
        }

        /// <summary>The target and its constraint for the subtitle, e.g. "target (6, 0), speed 9 m/s, high arc".</summary>
        public static string Describe(PlanTarget target)
        {
            string text = "target " + Svg.Pair(target.Point, 2);
            JumpConstraint c = target.Constraint;
            switch (c.Fixed)
            {
                case JumpConstraint.Quantity.Speed: return text + ", speed " + Svg.Label(c.Value, 2) + " m/s, " + (c.HighArc ? "high" : "low") + " arc";
                case JumpConstraint.Quantity.FlightTime: return text + ", flight " + Svg.Label(c.Value, 3) + " s";
                case JumpConstraint.Quantity.ApexHeight: return text + ", apex +" + Svg.Label(c.Value, 2) + " m";
                default: return text + ", least speed";
            }
        }

        /// <summary>The plan's outcome for the legend line, e.g. "found v (3.46, 8.31)"; empty for a run that was not planned.</summary>
        public static string Outcome(ModelRun run)
        {
            if (run.Plan == null) return "";
            JumpPlan plan = run.Plan.Value;
            string text = Names.Of(plan.Status);
            if (plan.Landing.Status != LandingStatus.None) text += " v " + Svg.Pair(plan.Velocity, 2);
            return text + " \u00b7 ";
        }
    }
}
