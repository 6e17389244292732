using BenchmarkDotNet.Attributes;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// Dense against sparse terrain: a 1 km hilly chain of 1 000 or 100 000 segments, 1 000 random hops along it with a capsule
    /// probe; Mean is per prediction.
    /// </summary>
    public class DenseTerrainBenchmarks
    {
        Workload m_Work;
        PredictionSettings m_Settings;

        /// <summary>Segments in the 1 km chain.</summary>
        [Params(1_000, 100_000)]
        public int Segments { get; set; }

        /// <summary>The predictor.</summary>
        [Params(Contender.Analytic, Contender.FixedStep, Contender.Ghost)]
        public Contender Contender { get; set; }

        /// <summary>Builds the terrain and launches (not timed).</summary>
        [GlobalSetup]
        public void Setup()
        {
            m_Work = Workloads.ForDenseTerrain(Segments, Workloads.DenseLaunches);
            m_Settings = Contenders.Settings(Contender);
        }

        /// <summary>Predicts every launch once.</summary>
        /// <returns>Sum of landing times.</returns>
        [Benchmark(OperationsPerInvoke = Workloads.DenseLaunches)]
        public float Predict() => Contenders.PredictAll(Contender, m_Settings, m_Work);
    }
}
