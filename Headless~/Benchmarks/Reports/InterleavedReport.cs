using System;
using System.Diagnostics;
using System.IO;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// The <c>interleaved</c> mode: the fixed-step model, the ghost loop and the analytic model timed back to back on each launch
    /// of the case sets and the dense-terrain sets, in one process, on the reference caster. Each launch is predicted by the three
    /// in turn, <see cref="Repeats"/> rounds over the whole set, and each contender's fastest time per launch is kept; the table
    /// gives the mean of those per-launch minima. On a shared machine this is steadier than timing the contenders one after the
    /// other (load that comes and goes hits all three alike, and a minimum drops the runs it interrupted).
    /// </summary>
    public static class InterleavedReport
    {
        /// <summary>Rounds over each launch set (the dense sets, ten times larger, get a quarter of them).</summary>
        public const int Repeats = 40;

        static readonly Contender[] s_Contenders = { Contender.FixedStep, Contender.Ghost, Contender.Analytic };

        /// <summary>Writes the table.</summary>
        /// <param name="writer">Destination.</param>
        public static void Write(TextWriter writer)
        {
            WarmUp();
            var table = new MarkdownTable("Launch set", "Launches", "FixedStep µs", "Ghost µs", "Analytic µs", "FixedStep / Ghost");
            foreach (CaseKind kind in Enum.GetValues<CaseKind>())
                AddRow(table, Workloads.ForCase(kind, kind == CaseKind.Batch ? Workloads.BatchAgents : Workloads.CaseLaunches), Repeats);
            foreach (int segments in ScalingReport.DenseSizes)
            {
                Workload dense = Workloads.ForDenseTerrain(segments, Workloads.DenseLaunches);
                AddRow(table, new Workload("Dense " + dense.Name, dense.Scene, dense.Launches, dense.Probe), Repeats / 4);
            }
            writer.WriteLine("### Fixed-step model, ghost loop and analytic model, interleaved per launch");
            writer.WriteLine();
            writer.WriteLine($"Mean over the launches of each contender's fastest of {Repeats} rounds ({Repeats / 4} for the dense sets), reference caster.");
            writer.WriteLine();
            table.Write(writer);
        }

        /// <summary>Seconds every contender predicts the first launch sets before anything is timed.</summary>
        public const double WarmUpSeconds = 1.5;

        /// <summary>
        /// Runs every contender over the case sets for <see cref="WarmUpSeconds"/>, so the runtime's tiered compilation has
        /// promoted the prediction code to fully optimised code before the first timed round (a single warm-up round left
        /// the first rows partly timing unoptimised code).
        /// </summary>
        static void WarmUp()
        {
            var settings = new PredictionSettings[s_Contenders.Length];
            for (int c = 0; c < s_Contenders.Length; c++)
                settings[c] = Contenders.Settings(s_Contenders[c]);
            CaseKind[] kinds = Enum.GetValues<CaseKind>();
            var works = new Workload[kinds.Length];
            for (int k = 0; k < kinds.Length; k++)
                works[k] = Workloads.ForCase(kinds[k], Workloads.CaseLaunches);
            var clock = Stopwatch.StartNew();
            while (clock.Elapsed.TotalSeconds < WarmUpSeconds)
            {
                foreach (Workload work in works)
                {
                    for (int c = 0; c < s_Contenders.Length; c++)
                        Contenders.PredictAll(s_Contenders[c], settings[c], work);
                }
            }
        }

        static void AddRow(MarkdownTable table, Workload work, int repeats)
        {
            int n = work.Launches.Length;
            var settings = new PredictionSettings[s_Contenders.Length];
            var best = new double[s_Contenders.Length, n];
            for (int c = 0; c < s_Contenders.Length; c++)
            {
                settings[c] = Contenders.Settings(s_Contenders[c]);
                for (int i = 0; i < n; i++)
                    best[c, i] = double.MaxValue;
            }
            ReferenceCaster caster = work.Caster;
            for (int round = 0; round <= repeats; round++) // round 0 warms up and is not kept
            {
                for (int i = 0; i < n; i++)
                {
                    // The order rotates from round to round (and launch to launch), so no contender always meets a launch's
                    // part of the world first: on the 100 000-segment set the first to run pays that part's cache misses.
                    for (int k = 0; k < s_Contenders.Length; k++)
                    {
                        int c = (k + round + i) % s_Contenders.Length;
                        long begin = Stopwatch.GetTimestamp();
                        Contenders.Predict(s_Contenders[c], settings[c], work.Launches[i], ref caster);
                        double us = (Stopwatch.GetTimestamp() - begin) * 1e6 / Stopwatch.Frequency;
                        if (round > 0)
                            best[c, i] = Math.Min(best[c, i], us);
                    }
                }
            }
            var mean = new double[s_Contenders.Length];
            for (int c = 0; c < s_Contenders.Length; c++)
            {
                for (int i = 0; i < n; i++)
                    mean[c] += best[c, i] / n;
            }
            table.Add(work.Name, MarkdownTable.Int(n), MarkdownTable.Num(mean[0]), MarkdownTable.Num(mean[1]), MarkdownTable.Num(mean[2]),
                MarkdownTable.Num(mean[0] / mean[1]));
        }
    }
}
