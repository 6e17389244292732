using System;
using System.Globalization;
using System.Threading.Tasks;
using CsCheck;
using NUnit.Framework;

namespace Touchdown.Properties
{
    /// <summary>
    /// Runs property samples with this suite's iteration counts. A normal run (CI) is deterministic: every property
    /// draws its inputs from fixed PCG streams, so the same commit always tests the same inputs, and a failure prints
    /// the stream, the seed and the input. <see cref="SeedVariable"/> = <c>fresh</c> switches to CsCheck's own sampler
    /// with fresh seeds and shrinking (a failure prints <c>CsCheck_Seed=…</c>, which replays it);
    /// <see cref="IterationsVariable"/> multiplies every count for a longer soak (see README.md).
    /// </summary>
    public static class PropertyRun
    {
        /// <summary>Environment variable: a positive multiplier on every property's iteration count (default 1).</summary>
        public const string IterationsVariable = "TOUCHDOWN_PROPERTY_SCALE";

        /// <summary>Environment variable: <c>fresh</c> for fresh random seeds; any other value or unset runs the fixed seeds.</summary>
        public const string SeedVariable = "TOUCHDOWN_PROPERTY_SEED";

        /// <summary>The fixed seed of a normal run.</summary>
        public const ulong FixedSeed = 20261218UL;

        /// <summary>Fixed streams a normal run splits its iterations over (one per worker).</summary>
        const int k_Streams = 4;

        /// <summary>The iteration count for a property whose CI count is <paramref name="ciIterations"/>, times the scale.</summary>
        /// <param name="ciIterations">Iterations in a normal run.</param>
        /// <returns>The scaled count (at least 1).</returns>
        public static long Iterations(long ciIterations)
        {
            string text = Environment.GetEnvironmentVariable(IterationsVariable);
            if (string.IsNullOrEmpty(text))
                return ciIterations;
            if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double scale) || !(scale > 0) || double.IsInfinity(scale))
                throw new ArgumentException(IterationsVariable + " must be a positive number, got \"" + text + "\".");
            return Math.Max(1L, (long)(ciIterations * scale));
        }

        /// <summary>True when the environment asks for fresh seeds.</summary>
        public static bool FreshSeeds => Environment.GetEnvironmentVariable(SeedVariable) == "fresh";

        /// <summary>Samples <paramref name="gen"/> <paramref name="iterations"/> times; throws with the seed and the input on a violation.</summary>
        /// <typeparam name="T">The generated input.</typeparam>
        /// <param name="gen">The input generator.</param>
        /// <param name="property">Throws <see cref="PropertyViolation"/> (or anything else) when the input breaks the property.</param>
        /// <param name="iterations">How many inputs to try.</param>
        /// <param name="print">Formats an input exactly (round-trip floats) for the failure report.</param>
        public static void Sample<T>(Gen<T> gen, Action<T> property, long iterations, Func<T, string> print)
        {
            if (FreshSeeds)
            {
                gen.Sample(property, writeLine: TestContext.Progress.WriteLine, iter: iterations, print: print);
                return;
            }
            long perStream = (iterations + k_Streams - 1) / k_Streams;
            Parallel.For(0, k_Streams, stream =>
            {
                var pcg = new PCG((uint)stream, FixedSeed);
                long count = Math.Min(perStream, iterations - stream * perStream);
                for (long i = 0; i < count; i++)
                {
                    T input = gen.Generate(pcg, null, out _);
                    try
                    {
                        property(input);
                    }
                    catch (Exception e)
                    {
                        throw new PropertyViolation(
                            $"property failed on fixed stream {stream}, seed {FixedSeed}, input {i} of {count} " +
                            $"(rerun with {SeedVariable}=fresh to search and shrink):{Environment.NewLine}{print(input)}{Environment.NewLine}{e.Message}");
                    }
                }
            });
        }
    }
}
