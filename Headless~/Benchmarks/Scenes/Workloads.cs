using System;
using System.Numerics;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// Builds every scene and launch set, deterministically from fixed seeds. The timed benchmarks, the cast counts and the
    /// accuracy tables draw from the same generators: the first <see cref="CaseLaunches"/> accuracy launches of a case are
    /// exactly the ones the benchmark times.
    /// </summary>
    public static class Workloads
    {
        /// <summary>Launches per single-prediction case (each benchmark invocation predicts all of them).</summary>
        public const int CaseLaunches = 100;

        /// <summary>Agents in the batch case.</summary>
        public const int BatchAgents = 1000;

        /// <summary>Segments of the batch terrain.</summary>
        public const int BatchSegments = 10_000;

        /// <summary>Launches per scaling point.</summary>
        public const int ScalingLaunches = 100;

        /// <summary>Gravity of every scene (world units per second²).</summary>
        public static readonly Vector2 Gravity = new Vector2(0f, -9.81f);

        /// <summary>The scene and <paramref name="count"/> launches of a case.</summary>
        /// <param name="kind">The case.</param>
        /// <param name="count">How many launches.</param>
        /// <returns>The workload.</returns>
        public static Workload ForCase(CaseKind kind, int count)
        {
            var scene = new Scene();
            var rng = new SplitMix(0x7D00UL + (ulong)kind);
            var launches = new LaunchState[count];
            switch (kind)
            {
                case CaseKind.Hop:
                    scene.AddEdgeChain(new[] { new Vector2(-50f, 0f), new Vector2(50f, 0f) });
                    for (int i = 0; i < count; i++)
                        launches[i] = Launch(rng.Range(-1, 1), rng.Range(0.3, 0.6), rng.Range(-4, 4), rng.Range(2, 4));
                    break;
                case CaseKind.Slope:
                    scene.AddEdgeChain(new[] { new Vector2(-10f, 0f), new Vector2(2f, 0f), new Vector2(12f, 5f), new Vector2(30f, 5f) });
                    for (int i = 0; i < count; i++)
                        launches[i] = Launch(rng.Range(-0.5, 0.5), rng.Range(0.3, 0.6), rng.Range(3, 5), rng.Range(4, 6));
                    break;
                case CaseKind.Fall:
                    scene.AddEdgeChain(new[] { new Vector2(-50f, 0f), new Vector2(50f, 0f) });
                    for (int i = 0; i < count; i++)
                        launches[i] = Launch(rng.Range(-1, 1), rng.Range(17.5, 21.5), rng.Range(-1, 1), rng.Range(-0.5, 0.5));
                    break;
                case CaseKind.Pit:
                    scene.AddEdgeChain(new[]
                    {
                        new Vector2(-4f, 0f), new Vector2(0f, 0f), new Vector2(0f, -3f),
                        new Vector2(6f, -3f), new Vector2(6f, 0f), new Vector2(9f, 0f),
                    });
                    scene.AddBox(new Vector2(4f, 1f), new Vector2(2f, 0.1f));
                    for (int i = 0; i < count; i++)
                        launches[i] = Launch(rng.Range(-1.2, -0.8), rng.Range(0.4, 0.6), rng.Range(4.5, 5.5), rng.Range(4.5, 5.5));
                    break;
                default:
                    Hills.AddTo(scene, BatchSegments, 0.25);
                    for (int i = 0; i < count; i++)
                    {
                        double x = rng.Range(-1200, 1200);
                        launches[i] = Launch(x, Hills.Height(x) + rng.Range(0.5, 1.5), rng.Range(-5, 5), rng.Range(2, 6));
                    }
                    break;
            }
            scene.Seal();
            return new Workload(kind.ToString(), scene, launches);
        }

        /// <summary>Jumps from just above flat ground that stay in the air for about <paramref name="seconds"/>.</summary>
        /// <param name="seconds">Target flight duration (s): the launch speed along up is |g|·T/2 (±2 %).</param>
        /// <param name="count">How many launches.</param>
        /// <returns>The workload.</returns>
        public static Workload ForDuration(double seconds, int count)
        {
            var scene = new Scene();
            scene.AddEdgeChain(new[] { new Vector2(-200f, 0f), new Vector2(200f, 0f) });
            scene.Seal();
            var rng = new SplitMix(0x7E00UL + (ulong)(seconds * 1000));
            var launches = new LaunchState[count];
            double up = 0.5 * -Gravity.Y * seconds;
            for (int i = 0; i < count; i++)
                launches[i] = Launch(rng.Range(-1, 1), rng.Range(0.3, 0.7), rng.Range(-3, 3), up * rng.Range(0.98, 1.02));
            return new Workload(seconds.ToString("0.##", System.Globalization.CultureInfo.InvariantCulture) + " s", scene, launches);
        }

        /// <summary>Hops near the middle of a hilly terrain of <paramref name="segments"/> 1 m segments (the same launches for every size).</summary>
        /// <param name="segments">Terrain size, ≥ 10 (the flights stay within ±5 m).</param>
        /// <param name="count">How many launches.</param>
        /// <returns>The workload.</returns>
        public static Workload ForTerrain(int segments, int count)
        {
            var scene = new Scene();
            Hills.AddTo(scene, segments, 1.0);
            scene.Seal();
            var rng = new SplitMix(0x7F00UL);
            var launches = new LaunchState[count];
            for (int i = 0; i < count; i++)
            {
                double x = rng.Range(-0.5, 0.5);
                launches[i] = Launch(x, Hills.Height(x) + rng.Range(1, 2), rng.Range(-1.5, 1.5), rng.Range(2, 4));
            }
            return new Workload(segments.ToString(System.Globalization.CultureInfo.InvariantCulture), scene, launches);
        }

        /// <summary>Length of the dense-terrain chain (world units).</summary>
        public const double DenseLength = 1000.0;

        /// <summary>Launches per dense-terrain size.</summary>
        public const int DenseLaunches = 1000;

        /// <summary>The capsule swept over the dense terrain: 0.5 m wide, 1 m tall (world units).</summary>
        public static readonly ProbeShape DenseProbe = ProbeShape.Capsule(new Vector2(0.5f, 1f));

        /// <summary>
        /// A 1 km hilly chain of <paramref name="segments"/> equal segments (1 cm each at 100 000) and random hops along all of it,
        /// swept with <see cref="DenseProbe"/>: the same launches for every size, each starting 0.3–1.5 m clear of the hills.
        /// </summary>
        /// <param name="segments">Segments in the chain, ≥ 10.</param>
        /// <param name="count">How many launches.</param>
        /// <returns>The workload.</returns>
        public static Workload ForDenseTerrain(int segments, int count)
        {
            var scene = new Scene();
            Hills.AddTo(scene, segments, DenseLength / segments);
            scene.Seal();
            var rng = new SplitMix(0x7F80UL);
            var launches = new LaunchState[count];
            for (int i = 0; i < count; i++)
            {
                double x = rng.Range(-0.45 * DenseLength, 0.45 * DenseLength);
                double top = double.NegativeInfinity;
                for (double u = -1.0; u <= 1.0; u += 0.01)
                    top = Math.Max(top, Hills.Height(x + u)); // the hills under the capsule and a margin, whatever the sampling
                launches[i] = Launch(x, top + 0.5 + rng.Range(0.3, 1.5), rng.Range(-5, 5), rng.Range(1, 6));
            }
            return new Workload(segments.ToString(System.Globalization.CultureInfo.InvariantCulture), scene, launches, DenseProbe);
        }

        static LaunchState Launch(double x, double y, double vx, double vy) =>
            new LaunchState(new Vector2((float)x, (float)y), new Vector2((float)vx, (float)vy), Gravity);
    }
}
