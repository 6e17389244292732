using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

namespace Touchdown.Conformance
{
    /// <summary>The tallies of one collision detection mode over a run.</summary>
    public sealed class ModeReport
    {
        /// <summary>The mode.</summary>
        public readonly CollisionDetection Mode;
        /// <summary>Scenes run.</summary>
        public int Scenes;
        /// <summary>Scenes where Box2D began a contact.</summary>
        public int TruthLandings;
        /// <summary>Of those, in the TOI phase.</summary>
        public int ToiLandings;
        /// <summary>Scenes where the core predicted a landing.</summary>
        public int PredictedLandings;
        /// <summary>Scenes where both agree on whether there is a contact.</summary>
        public int HitAgree;
        /// <summary>Box2D landings predicted in the same step.</summary>
        public int StepExact;
        /// <summary>Same-step landings on the same surface.</summary>
        public int SameSurface;
        /// <summary>Time errors (ms) of same-step landings, all and TOI-phase only.</summary>
        public readonly List<double> TimeErrors = new List<double>(), ToiTimeErrors = new List<double>();
        /// <summary>Point errors (mm) of same-step landings.</summary>
        public readonly List<double> PointErrors = new List<double>();
        /// <summary>Descriptions of the first disagreements.</summary>
        public readonly List<string> Failures = new List<string>();

        /// <summary>Creates an empty report.</summary>
        public ModeReport(CollisionDetection mode) => Mode = mode;

        /// <summary>Share of scenes where both agree on a contact.</summary>
        public double HitAgreement => Scenes > 0 ? (double)HitAgree / Scenes : 0;
        /// <summary>Share of Box2D landings predicted in the same step.</summary>
        public double StepExactShare => TruthLandings > 0 ? (double)StepExact / TruthLandings : 0;

        /// <summary>Adds one scene's outcome; keeps a description of a disagreement.</summary>
        public void Add(Scene s, in Truth truth, in LandingResult r, int seed)
        {
            Scenes++;
            bool predicted = r.Status == LandingStatus.Landed;
            if (truth.Landed) TruthLandings++;
            if (truth.Landed && truth.InToi) ToiLandings++;
            if (predicted) PredictedLandings++;
            if (predicted == truth.Landed) HitAgree++;
            bool exact = truth.Landed && predicted && r.Step == truth.Step;
            if (exact)
            {
                StepExact++;
                if (r.SurfaceId == truth.SurfaceId) SameSurface++;
                if (!double.IsNaN(truth.Time))
                {
                    double ms = Math.Abs(r.Time - truth.Time) * 1000;
                    TimeErrors.Add(ms);
                    if (truth.InToi) ToiTimeErrors.Add(ms);
                }
                PointErrors.Add(Prediction.ToManifold(r.Point, truth) * 1000);
            }
            if ((predicted != truth.Landed || (truth.Landed && !exact)) && Failures.Count < 12)
                Failures.Add($"seed {seed} {s.Describe()}\n    Box2D: {(truth.Landed ? $"step {truth.Step} ({(truth.InToi ? "TOI" : "collide")} phase) surface {truth.SurfaceId} t {truth.Time:F6} body ({truth.CenterOfMass.X:R}, {truth.CenterOfMass.Y:R})" : "no contact")}"
                    + $"\n    core:  {r.Status} step {r.Step} surface {r.SurfaceId} t {r.Time:F6} body ({r.CenterOfMass.X:R}, {r.CenterOfMass.Y:R})");
        }

        /// <summary>The p-quantile (nearest rank) of <paramref name="values"/>; NaN when empty.</summary>
        public static double Quantile(List<double> values, double p)
        {
            if (values.Count == 0) return double.NaN;
            var sorted = new List<double>(values);
            sorted.Sort();
            int rank = (int)Math.Ceiling(p * sorted.Count) - 1;
            return sorted[Math.Max(0, Math.Min(sorted.Count - 1, rank))];
        }

        /// <summary>One markdown table row.</summary>
        public string Row()
        {
            string P(double v) => double.IsNaN(v) ? "–" : v.ToString(v < 0.1 ? "0.0000" : "0.###", CultureInfo.InvariantCulture);
            string Pct(int n, int of) => of > 0 ? (100.0 * n / of).ToString("0.00", CultureInfo.InvariantCulture) + " %" : "–";
            return new StringBuilder().Append("| ").Append(Mode).Append(" | ").Append(Scenes).Append(" | ").Append(TruthLandings)
                .Append(" (").Append(ToiLandings).Append(" TOI) | ").Append(PredictedLandings)
                .Append(" | ").Append(Pct(HitAgree, Scenes)).Append(" | ").Append(Pct(StepExact, TruthLandings))
                .Append(" | ").Append(Pct(SameSurface, StepExact))
                .Append(" | ").Append(P(Quantile(ToiTimeErrors, 0.5))).Append(" / ").Append(P(Quantile(ToiTimeErrors, 0.95)))
                .Append(" | ").Append(P(Quantile(TimeErrors, 0.5))).Append(" / ").Append(P(Quantile(TimeErrors, 0.95)))
                .Append(" | ").Append(P(Quantile(PointErrors, 0.5))).Append(" / ").Append(P(Quantile(PointErrors, 0.95))).Append(" |").ToString();
        }

        /// <summary>The table header matching <see cref="Row"/>.</summary>
        public const string Header =
            "| Mode | Scenes | Box2D contacts | Predicted | Hit agreement | Step-exact | Same surface | Time err vs b2TimeOfImpact, TOI-phase median / p95 (ms) | Time err, all median / p95 (ms) | Point err vs manifold median / p95 (mm) |\n"
            + "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |";
    }
}
