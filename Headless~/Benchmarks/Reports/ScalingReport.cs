using System;
using System.IO;

namespace Touchdown.Benchmarks
{
    /// <summary>Casts against flight duration and terrain size (the timed counterparts are DurationBenchmarks and TerrainBenchmarks).</summary>
    public static class ScalingReport
    {
        /// <summary>Target flight durations (s); the same values as <see cref="DurationBenchmarks.Seconds"/>.</summary>
        public static readonly double[] Durations = { 0.25, 0.5, 1.0, 2.0, 5.0, 10.0 };

        /// <summary>Terrain sizes (segments); the same values as <see cref="TerrainBenchmarks.Segments"/>.</summary>
        public static readonly int[] Sizes = { 10, 100, 1_000, 10_000, 100_000 };

        /// <summary>Dense-terrain sizes (segments in 1 km); the same values as <see cref="DenseTerrainBenchmarks.Segments"/>.</summary>
        public static readonly int[] DenseSizes = { 1_000, 100_000 };

        /// <summary>Writes the three tables.</summary>
        /// <param name="writer">Destination.</param>
        /// <param name="countMismatches">Adds predictions whose reported casts differ from the counted ones.</param>
        public static void Write(TextWriter writer, ref int countMismatches)
        {
            var duration = new MarkdownTable(Header("Target flight"));
            foreach (double seconds in Durations)
                AddRow(duration, Workloads.ForDuration(seconds, Workloads.ScalingLaunches), ref countMismatches);
            var terrain = new MarkdownTable(Header("Segments"));
            foreach (int segments in Sizes)
                AddRow(terrain, Workloads.ForTerrain(segments, Workloads.ScalingLaunches), ref countMismatches);

            var dense = new MarkdownTable(Header("Segments in 1 km"));
            foreach (int segments in DenseSizes)
                AddRow(dense, Workloads.ForDenseTerrain(segments, Workloads.DenseLaunches), ref countMismatches);

            writer.WriteLine("### Scaling with flight duration (jumps onto flat ground, 100 launches per row)");
            writer.WriteLine();
            duration.Write(writer);
            writer.WriteLine("### Scaling with terrain size (the same 100 hops, hilly terrain of 1 m segments)");
            writer.WriteLine();
            terrain.Write(writer);
            writer.WriteLine("### Dense terrain (1 000 hops along a 1 km chain, capsule probe 0.5 × 1 m)");
            writer.WriteLine();
            dense.Write(writer);
        }

        static string[] Header(string first) => new[]
            {
                first, "Mean flight (s)", "FixedStep casts", "Ghost casts", "Ghost / FixedStep", "Analytic casts",
                "Step ≠ ghost", "Point ≠ ghost > 0.1 mm",
            };

        static void AddRow(MarkdownTable table, Workload work, ref int countMismatches)
        {
            Outcome[] fixedStep = Runs.Predict(Contender.FixedStep, work, out int m1);
            Outcome[] ghost = Runs.Predict(Contender.Ghost, work, out int m2);
            Outcome[] analytic = Runs.Predict(Contender.Analytic, work, out int m3);
            countMismatches += m1 + m2 + m3;
            var flight = new Samples();
            int step = 0, far = 0;
            for (int i = 0; i < ghost.Length; i++)
            {
                if (ghost[i].Landed)
                    flight.Add(ghost[i].Time);
                if (fixedStep[i].Landed != ghost[i].Landed || fixedStep[i].Step != ghost[i].Step)
                    step++;
                if (1000.0 * Vector2d.From(ghost[i].Body).DistanceTo(fixedStep[i].Body) > 0.1)
                    far++;
            }
            double f = CastsReport.CastSamples(fixedStep).Mean, g = CastsReport.CastSamples(ghost).Mean;
            table.Add(work.Name, MarkdownTable.Num(flight.Mean), MarkdownTable.Num(f), MarkdownTable.Num(g), MarkdownTable.Num(g / f),
                MarkdownTable.Num(CastsReport.CastSamples(analytic).Mean), MarkdownTable.Int(step), MarkdownTable.Int(far));
        }
    }
}
