using System;
using System.Diagnostics;
using System.IO;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// The <c>ghost</c> mode: <see cref="Flights"/> flights in a <see cref="Box2DLevel"/>, predicted three ways in one process
    /// against the same Box2D world: (a) the ghost, a Box2D body stepped until <c>BeginContact</c> (<see cref="Box2DGhost"/>);
    /// (b) Touchdown's fixed-step model with a <see cref="Box2DCaster"/> sweeping the same circle (one native call per cast that
    /// runs Box2D's broad and narrow phase, as <c>Physics2D.CircleCast</c> does in Unity); (c) the paper's method at
    /// Δt = 0.02 s with Box2D ray casts (a point probe). Each flight is timed <see cref="Repeats"/> times per method, the three
    /// interleaved flight by flight so load on the machine hits them alike, and its fastest run is kept. The last line is the
    /// one-line summary. <c>TD_GHOST_SEED=&lt;number&gt;</c> draws other flights (the documented run uses the default seed);
    /// <c>TD_GHOST_DEBUG=1</c> also prints every flight whose step differs from the ghost's or between the
    /// two casters.
    /// </summary>
    public static class GhostReport
    {
        /// <summary>Flights measured.</summary>
        public const int Flights = 1000;

        /// <summary>The seed of the documented run's flights.</summary>
        const ulong k_FlightSeed = 0x6405UL;

        /// <summary>Timed runs per flight and method (the fastest is kept).</summary>
        public const int Repeats = 5;

        static readonly float[] s_Radii = { 0.15f, 0.25f, 0.35f, 0.5f };
        const float k_PolygonSkin = 0.01f; // b2_polygonRadius: the skin of every edge and polygon in the level

        /// <summary>Runs the benchmark and writes its tables; the last line is the summary.</summary>
        /// <param name="writer">Destination.</param>
        /// <returns>0, or 3 when Box2D is unavailable (then the benchmark did not run and says so).</returns>
        public static int Write(TextWriter writer)
        {
            if (!Box2DLibrary.IsAvailable)
            {
                writer.WriteLine("ghost: NOT RUN: Box2D 2.4.1 is unavailable (" + Box2DLibrary.Problem + ")");
                return 3;
            }

            using var level = new Box2DLevel();
            GhostFlight[] flights = MakeFlights(level);
            // Box2D's rules see only the sum of the two radii: a circle of radius r against an edge or polygon (skin 0.01)
            // touches at core distance r + 0.01. The fixed-step model takes that sum as the probe's radius plus its contact
            // skin, and the skin is also where the time-of-impact target comes from (max(slop, skin − 3·slop)): so the
            // circle is described as radius r − 0.01 with a skin of 0.02, as the conformance suite does
            // (Documentation~/how-it-works.md, "When the engine registers the contact").
            PredictionSettings fixedStep = Contenders.Settings(Contender.FixedStep);
            fixedStep.ContactOffset = 2f * k_PolygonSkin;
            PredictionSettings paper = Contenders.Settings(Contender.Paper_20ms);
            float h = fixedStep.FixedDeltaTime;
            int maxSteps = fixedStep.EffectiveSteps;
            var shaped = new Box2DCaster[s_Radii.Length];
            for (int r = 0; r < s_Radii.Length; r++)
                shaped[r] = new Box2DCaster(level, ProbeShape.Circle(s_Radii[r] - k_PolygonSkin));
            var ray = new Box2DCaster(level, ProbeShape.Point);
            ReferenceWorld reference = level.ToReferenceWorld();
            var referenceCasters = new ReferenceCaster[s_Radii.Length];
            for (int r = 0; r < s_Radii.Length; r++)
                referenceCasters[r] = new ReferenceCaster(reference, ProbeShape.Circle(s_Radii[r] - k_PolygonSkin));

            var ghostStep = new int[Flights];
            var result = new LandingResult[Flights];
            int casterAgree = 0;
            var paperCasts = new Samples();
            var touchdownCasts = new Samples();
            var ghostSteps = new Samples();
            for (int i = 0; i < Flights; i++) // also the warm-up pass
            {
                ghostStep[i] = Box2DGhost.Land(level, flights[i], h, maxSteps, out _);
                ref Box2DCaster caster = ref shaped[RadiusIndex(flights[i].Radius)];
                result[i] = LandingSolver.Predict(flights[i].Launch, fixedStep, ref caster);
                paperCasts.Add(LandingSolver.Predict(flights[i].Launch, paper, ref ray).CastCount);
                touchdownCasts.Add(result[i].CastCount);
                LandingResult onReference = LandingSolver.Predict(flights[i].Launch, fixedStep, ref referenceCasters[RadiusIndex(flights[i].Radius)]);
                if (onReference.HasLanded == result[i].HasLanded && onReference.Step == result[i].Step)
                    casterAgree++;
                else if (Environment.GetEnvironmentVariable("TD_GHOST_DEBUG") == "1")
                    writer.WriteLine($"flight {i}: ghost {ghostStep[i]}, Box2D caster {result[i].Step}, reference caster {onReference.Step}");
                if (Environment.GetEnvironmentVariable("TD_GHOST_DEBUG") == "1" && result[i].Step != ghostStep[i])
                    writer.WriteLine($"flight {i}: ghost {ghostStep[i]}, Touchdown {result[i].Step} ({result[i].Status}), radius {flights[i].Radius}, at {flights[i].Launch.Position}, velocity {flights[i].Launch.Velocity}");
                ghostSteps.Add(ghostStep[i]);
            }

            var ghostTicks = Filled(long.MaxValue);
            var touchdownTicks = Filled(long.MaxValue);
            var paperTicks = Filled(long.MaxValue);
            var referenceTicks = Filled(long.MaxValue);
            for (int rep = 0; rep < Repeats; rep++)
            {
                for (int i = 0; i < Flights; i++)
                {
                    Box2DGhost.Land(level, flights[i], h, maxSteps, out long g);
                    ref Box2DCaster caster = ref shaped[RadiusIndex(flights[i].Radius)];
                    long t0 = Stopwatch.GetTimestamp();
                    LandingSolver.Predict(flights[i].Launch, fixedStep, ref caster);
                    long t1 = Stopwatch.GetTimestamp();
                    LandingSolver.Predict(flights[i].Launch, paper, ref ray);
                    long t2 = Stopwatch.GetTimestamp();
                    LandingSolver.Predict(flights[i].Launch, fixedStep, ref referenceCasters[RadiusIndex(flights[i].Radius)]);
                    referenceTicks[i] = Math.Min(referenceTicks[i], Stopwatch.GetTimestamp() - t2);
                    ghostTicks[i] = Math.Min(ghostTicks[i], g);
                    touchdownTicks[i] = Math.Min(touchdownTicks[i], t1 - t0);
                    paperTicks[i] = Math.Min(paperTicks[i], t2 - t1);
                }
            }

            int identical = 0, early = 0, late = 0, farOff = 0, landedDiffers = 0;
            var ghostUs = new Samples();
            var touchdownUs = new Samples();
            var paperUs = new Samples();
            var referenceUs = new Samples();
            var speedup = new Samples();
            var paperSpeedup = new Samples();
            for (int i = 0; i < Flights; i++)
            {
                bool ghostLanded = ghostStep[i] > 0;
                if (ghostLanded != result[i].HasLanded)
                    landedDiffers++;
                else if (result[i].Step == ghostStep[i])
                    identical++;
                else if (result[i].Step == ghostStep[i] - 1)
                    early++;
                else if (result[i].Step == ghostStep[i] + 1)
                    late++;
                else
                    farOff++;
                ghostUs.Add(Micro(ghostTicks[i]));
                touchdownUs.Add(Micro(touchdownTicks[i]));
                paperUs.Add(Micro(paperTicks[i]));
                referenceUs.Add(Micro(referenceTicks[i]));
                speedup.Add(ghostTicks[i] / (double)touchdownTicks[i]);
                paperSpeedup.Add(ghostTicks[i] / (double)paperTicks[i]);
            }

            writer.WriteLine("### Ghost simulation against Touchdown on Box2D 2.4.1");
            if (!string.IsNullOrEmpty(Environment.GetEnvironmentVariable("TD_GHOST_SEED")))
            {
                writer.WriteLine();
                writer.WriteLine("Flights drawn with TD_GHOST_SEED=" + Environment.GetEnvironmentVariable("TD_GHOST_SEED") + " (not the documented run's).");
            }
            writer.WriteLine();
            writer.WriteLine($"Level: {level.FixtureCount} static fixtures ({Box2DLevel.GroundEdges} ground edges, {Box2DLevel.Platforms} rotated platforms, "
                + $"{Box2DLevel.Rocks} rocks) over 300 m; {Flights} circle bodies (radius 0.15–0.5 m), 50 Hz, continuous collision; "
                + $"fastest of {Repeats} interleaved runs per flight and method.");
            writer.WriteLine();
            var times = new MarkdownTable("Method", "Median µs", "p10 µs", "p90 µs", "Mean steps / casts", "Max steps / casts");
            times.Add("(a) Ghost: Box2D body stepped to BeginContact", Num(ghostUs.Median), Num(ghostUs.Percentile(0.1)), Num(ghostUs.Percentile(0.9)),
                Num(ghostSteps.Mean) + " steps", MarkdownTable.Int((long)ghostSteps.Max) + " steps");
            times.Add("(b) Touchdown fixed-step, Box2D shape casts", Num(touchdownUs.Median), Num(touchdownUs.Percentile(0.1)), Num(touchdownUs.Percentile(0.9)),
                Num(touchdownCasts.Mean) + " casts", MarkdownTable.Int((long)touchdownCasts.Max) + " casts");
            times.Add("(c) Paper, Δt = 0.02 s, Box2D ray casts", Num(paperUs.Median), Num(paperUs.Percentile(0.1)), Num(paperUs.Percentile(0.9)),
                Num(paperCasts.Mean) + " casts", MarkdownTable.Int((long)paperCasts.Max) + " casts");
            times.Add("(d) Touchdown fixed-step, reference caster (same cores)", Num(referenceUs.Median), Num(referenceUs.Percentile(0.1)), Num(referenceUs.Percentile(0.9)),
                Num(touchdownCasts.Mean) + " casts", "–");
            times.Write(writer);

            var ratios = new MarkdownTable("Speedup over the ghost (per flight)", "Median", "p10", "p90", "Min");
            ratios.Add("(b) Touchdown fixed-step", Ratio(speedup.Median), Ratio(speedup.Percentile(0.1)), Ratio(speedup.Percentile(0.9)), Ratio(speedup.Min));
            ratios.Add("(c) Paper, Δt = 0.02 s", Ratio(paperSpeedup.Median), Ratio(paperSpeedup.Percentile(0.1)), Ratio(paperSpeedup.Percentile(0.9)), Ratio(paperSpeedup.Min));
            ratios.Write(writer);

            var steps = new MarkdownTable("Touchdown step vs Box2D BeginContact step", "Flights");
            steps.Add("identical", MarkdownTable.Int(identical));
            steps.Add("one step early", MarkdownTable.Int(early));
            steps.Add("one step late", MarkdownTable.Int(late));
            steps.Add("further off", MarkdownTable.Int(farOff));
            steps.Add("landed in one, not the other", MarkdownTable.Int(landedDiffers));
            steps.Write(writer);
            writer.WriteLine($"The same fixed-step predictions on the reference caster over the fixtures' cores land in the same step as on the Box2D caster in {casterAgree} of {Flights} flights.");
            writer.WriteLine();

            writer.WriteLine(FormattableString.Invariant(
                $"ghost-vs-touchdown: flights {Flights}, identical steps {identical}/{Flights}, median speedup {speedup.Median:0.0}x, p10 speedup {speedup.Percentile(0.1):0.0}x"));
            return 0;
        }

        static GhostFlight[] MakeFlights(Box2DLevel level)
        {
            string seedText = Environment.GetEnvironmentVariable("TD_GHOST_SEED");
            ulong seed = string.IsNullOrEmpty(seedText) ? k_FlightSeed : ulong.Parse(seedText, System.Globalization.CultureInfo.InvariantCulture);
            var rng = new SplitMix(seed);
            var flights = new GhostFlight[Flights];
            var found = new IntPtr[8];
            for (int i = 0; i < Flights;)
            {
                float x = (float)rng.Range(Box2DLevel.Left + 20, -Box2DLevel.Left - 20);
                var at = new Vector2(x, Box2DLevel.GroundHeight(x) + (float)rng.Range(1.0, 10.0));
                var velocity = new Vector2((float)rng.Range(-6, 6), (float)rng.Range(-3, 8));
                float radius = s_Radii[(int)(rng.NextBits() % (ulong)s_Radii.Length)];
                var clear = new Vector2(radius + 0.3f);
                if (level.World.QueryAabb(at - clear, at + clear, found) > 0)
                    continue; // starts near a fixture: draw again
                flights[i++] = new GhostFlight(new LaunchState(at, velocity, Workloads.Gravity), radius);
            }
            return flights;
        }

        static int RadiusIndex(float radius) => Array.IndexOf(s_Radii, radius);

        static long[] Filled(long value)
        {
            var a = new long[Flights];
            Array.Fill(a, value);
            return a;
        }

        static double Micro(long ticks) => ticks * 1e6 / Stopwatch.Frequency;

        static string Num(double value) => MarkdownTable.Num(value);

        static string Ratio(double value) => value.ToString("0.0", System.Globalization.CultureInfo.InvariantCulture) + "×";
    }
}
