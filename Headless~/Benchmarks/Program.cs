using System;
using System.Collections.Generic;
using BenchmarkDotNet.Reports;
using BenchmarkDotNet.Running;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// Entry point. <c>bench</c> runs the BenchmarkDotNet suites (all of them unless a <c>--filter</c> is given);
    /// <c>accuracy</c>, <c>casts</c> and <c>plan</c> print markdown tables. See Documentation~/performance.md.
    /// </summary>
    public static class Program
    {
        /// <summary>Runs the chosen mode.</summary>
        /// <param name="args">Mode, then (for <c>bench</c>) BenchmarkDotNet's own arguments.</param>
        /// <returns>0 on success, 1 when a benchmark failed, 2 for an unknown mode.</returns>
        public static int Main(string[] args)
        {
            string mode = args.Length > 0 ? args[0] : "help";
            switch (mode)
            {
                case "bench":
                    return Bench(args[1..]);
                case "accuracy":
                    MachineInfo.Write(Console.Out);
                    AccuracyReport.Write(Console.Out);
                    return 0;
                case "plan":
                    MachineInfo.Write(Console.Out);
                    PlanReport.Write(Console.Out);
                    return 0;
                case "casts":
                    MachineInfo.Write(Console.Out);
                    CastsReport.Write(Console.Out);
                    return 0;
                default:
                    Console.WriteLine("usage: dotnet run -c Release --project Headless~/Benchmarks -- <mode>");
                    Console.WriteLine("  bench [--filter <glob>] [other BenchmarkDotNet options]   time and allocation (all suites by default)");
                    Console.WriteLine("  accuracy                                                   landing error tables (markdown)");
                    Console.WriteLine("  casts                                                      casts, scaling and allocation tables (markdown)");
                    Console.WriteLine("  plan                                                       jump planner: casts, model runs, µs and bytes per plan (markdown)");
                    return mode == "help" || mode == "--help" ? 0 : 2;
            }
        }

        static int Bench(string[] rest)
        {
            var arguments = new List<string>(rest);
            if (!arguments.Contains("--filter") && !arguments.Contains("-f") && !arguments.Contains("--list"))
                arguments.AddRange(new[] { "--filter", "*" });
            MachineInfo.Write(Console.Out);
            IEnumerable<Summary> summaries = BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(arguments.ToArray(), BenchConfig.Create());
            foreach (Summary summary in summaries)
            {
                if (summary.HasCriticalValidationErrors)
                    return 1;
                foreach (BenchmarkReport report in summary.Reports)
                    if (!report.Success)
                        return 1;
            }
            return 0;
        }
    }
}
