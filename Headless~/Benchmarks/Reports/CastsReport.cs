using System;
using System.IO;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// The <c>casts</c> mode: casts issued per prediction for every contender and case, the cast reduction of the fixed-step
    /// model against the ghost loop (issue 7's 4× target), the scaling tables, and the allocation check. Deterministic.
    /// </summary>
    public static class CastsReport
    {
        /// <summary>Flights longer than this (s, engine truth) count for the 4× target.</summary>
        public const double LongFlight = 1.0;

        /// <summary>The reduction issue 7 asks for on long flights.</summary>
        public const double TargetRatio = 4.0;

        /// <summary>Writes every table.</summary>
        /// <param name="writer">Destination.</param>
        public static void Write(TextWriter writer)
        {
            int countMismatches = 0;
            WritePerCase(writer, ref countMismatches);
            WriteReduction(writer);
            ScalingReport.Write(writer, ref countMismatches);
            AllocationReport.Write(writer);
            writer.WriteLine("Predictions whose reported CastCount differs from the counting wrapper's count: "
                + MarkdownTable.Int(countMismatches) + ".");
            writer.WriteLine();
        }

        static void WritePerCase(TextWriter writer, ref int countMismatches)
        {
            var header = new string[1 + Enum.GetValues<CaseKind>().Length];
            header[0] = "Contender";
            foreach (CaseKind kind in Enum.GetValues<CaseKind>())
                header[1 + (int)kind] = kind + " mean / max";
            var table = new MarkdownTable(header);
            var works = new Workload[header.Length - 1];
            foreach (CaseKind kind in Enum.GetValues<CaseKind>())
                works[(int)kind] = Workloads.ForCase(kind, kind == CaseKind.Batch ? Workloads.BatchAgents : Workloads.CaseLaunches);
            foreach (Contender c in Contenders.All)
            {
                var row = new string[header.Length];
                row[0] = c.ToString();
                for (int k = 0; k < works.Length; k++)
                {
                    Outcome[] outcomes = Runs.Predict(c, works[k], out int mismatches);
                    countMismatches += mismatches;
                    Samples casts = CastSamples(outcomes);
                    row[1 + k] = MarkdownTable.Num(casts.Mean) + " / " + MarkdownTable.Int((long)casts.Max);
                }
                table.Add(row);
            }
            writer.WriteLine("### Casts per prediction");
            writer.WriteLine();
            writer.WriteLine("The launch sets the benchmarks time (100 per case, the 1 000 batch agents), counted by a wrapper around ReferenceCaster.");
            writer.WriteLine();
            table.Write(writer);
        }

        static void WriteReduction(TextWriter writer)
        {
            var table = new MarkdownTable(
                "Launch set", "Flights", "Mean flight (s)", "FixedStep casts", "Ghost casts", "Ghost / FixedStep",
                "Flights > 1 s", "Ghost / FixedStep > 1 s", "Min ratio > 1 s", "Median ratio > 1 s", "Flights > 1 s at ≥ 4×");
            foreach (CaseKind kind in Enum.GetValues<CaseKind>())
                AddReductionRow(table, Workloads.ForCase(kind, kind == CaseKind.Batch ? Workloads.BatchAgents : AccuracyReport.LaunchesPerCase));
            foreach (double seconds in ScalingReport.Durations)
                AddReductionRow(table, Workloads.ForDuration(seconds, Workloads.ScalingLaunches));
            writer.WriteLine("### Cast reduction: fixed-step model vs ghost loop");
            writer.WriteLine();
            writer.WriteLine("Case sets of the accuracy mode and the jump sets of the duration scaling; flight = engine-truth landing time.");
            writer.WriteLine("Ghost / FixedStep = total casts of the ghost loop over total casts of the fixed-step model; the per-flight ratios");
            writer.WriteLine("compare the same launch (both land in the same step; see the accuracy mode).");
            writer.WriteLine();
            table.Write(writer);
        }

        static void AddReductionRow(MarkdownTable table, Workload work)
        {
            Outcome[] fixedStep = Runs.Predict(Contender.FixedStep, work, out _);
            Outcome[] ghost = Runs.Predict(Contender.Ghost, work, out _);
            TruthHit[] engine = Runs.Engine(work, true);
            var flight = new Samples();
            var longRatio = new Samples();
            double fixedSum = 0, ghostSum = 0, fixedLong = 0, ghostLong = 0;
            for (int i = 0; i < ghost.Length; i++)
            {
                fixedSum += fixedStep[i].Casts;
                ghostSum += ghost[i].Casts;
                if (!engine[i].Landed)
                    continue;
                flight.Add(engine[i].Time);
                if (engine[i].Time > LongFlight)
                {
                    longRatio.Add(ghost[i].Casts / (double)fixedStep[i].Casts);
                    fixedLong += fixedStep[i].Casts;
                    ghostLong += ghost[i].Casts;
                }
            }
            table.Add(work.Name, MarkdownTable.Int(ghost.Length), MarkdownTable.Num(flight.Mean),
                MarkdownTable.Num(fixedSum / ghost.Length), MarkdownTable.Num(ghostSum / ghost.Length), MarkdownTable.Num(ghostSum / fixedSum),
                MarkdownTable.Int(longRatio.Count), MarkdownTable.Num(fixedLong > 0 ? ghostLong / fixedLong : double.NaN), MarkdownTable.Num(longRatio.Min), MarkdownTable.Num(longRatio.Median),
                MarkdownTable.Int(longRatio.CountAtLeast(TargetRatio)));
        }

        /// <summary>The cast counts of a set of outcomes.</summary>
        /// <param name="outcomes">The outcomes.</param>
        /// <returns>Their casts.</returns>
        public static Samples CastSamples(Outcome[] outcomes)
        {
            var casts = new Samples();
            foreach (Outcome o in outcomes)
                casts.Add(o.Casts);
            return casts;
        }
    }
}
