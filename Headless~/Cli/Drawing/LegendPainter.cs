using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>The legend under a panel: one row per model with its line style and what it predicted.</summary>
    internal static class LegendPainter
    {
        public const double RowHeight = 19;

        public static void Paint(Svg svg, double left, double top, List<ModelRun> runs)
        {
            for (int i = 0; i < runs.Count; i++)
            {
                ModelRun run = runs[i];
                double y = top + i * RowHeight;
                var a = new Vector2((float)left, (float)y - 4);
                var b = new Vector2((float)left + 34, (float)y - 4);
                svg.Line(a, b, ModelStyle.Stroke(run.Model));
                svg.Circle((a + b) / 2, ModelStyle.DotRadius(run.Model), ModelStyle.Dot(run.Model));
                svg.Text(left + 42, y, Names.Of(run.Model), "class=\"legend bold\" fill=\"" + ModelStyle.Color(run.Model) + "\"");
                svg.Text(left + 126, y, "\u0394t " + Svg.Label(run.Step, 3) + " s", "class=\"legend\"");
                svg.Text(left + 200, y, Summary(run), "class=\"legend\"");
            }
        }

        /// <summary>One line: when, at which step, on what and where, at what cost; or the status when nothing was hit.</summary>
        public static string Summary(ModelRun run) => PlanPainter.Outcome(run) + Landing(run) + Sequence(run);

        /// <summary>The contacts after the first and why the sequence stopped, e.g. " · +3 bounces, at-rest"; empty without bounces.</summary>
        static string Sequence(ModelRun run)
        {
            if (run.Bounces == null || run.Bounces.Result.Count < 2) return "";
            int later = run.Bounces.Result.Count - 1;
            return " \u00b7 +" + later + (later == 1 ? " contact, " : " contacts, ") + Names.Of(run.Bounces.Result.Status);
        }

        static string Landing(ModelRun run)
        {
            LandingResult r = run.Result;
            if (!run.Hit)
            {
                string status = Names.Of(r.Status);
                if (r.Status == LandingStatus.NoLanding)
                    status += " within " + Svg.Label(run.Settings.EffectiveSteps * run.Step, 2) + " s";
                return status + " \u00b7 " + Casts(r.CastCount);
            }
            string what = r.Status == LandingStatus.StartedInside ? "touching at start" : "lands at t = " + Svg.Label(r.Time, 4) + " s";
            // A plan or a sequence says more on the line, so it leaves out the contact point (the drawing shows it).
            string point = run.Plan == null && run.Bounces == null ? " \u00b7 point " + Svg.Pair(r.Point, 3) : "";
            return what + ", step " + r.Step + " \u00b7 " + Names.Of(r.Surface) + " " + Svg.Label(r.SurfaceAngle, 1) + "\u00b0"
                + point + " \u00b7 " + Casts(r.CastCount);
        }

        static string Casts(int count) => count + (count == 1 ? " cast" : " casts");
    }
}
