using System;
using System.Diagnostics;
using System.Globalization;
using NUnit.Framework;

namespace Touchdown.Conformance
{
    /// <summary>
    /// The fixed-step model against Box2D 2.4.1 on generated scenes, in both collision detection modes. The normal run uses
    /// a fixed seed and 2 000 scenes; <c>TOUCHDOWN_CONFORMANCE_SEED</c> (a number, or <c>random</c> for a fresh one) and
    /// <c>TOUCHDOWN_CONFORMANCE_SCENES</c> change them. The report goes to the test output; a failure names the seed and
    /// prints the first disagreeing scenes in full.
    /// </summary>
    public class ConformanceTests : RequiresBox2D
    {
        /// <summary>The seed of the normal run.</summary>
        public const int FixedSeed = 20261218;
        const int k_DefaultScenes = 2000;

        static ModeReport s_Continuous, s_Discrete;
        static int s_Seed;

        /// <summary>Runs every scene once in each mode (Box2D and the core) before the checks.</summary>
        [OneTimeSetUp]
        public void RunScenes()
        {
            if (s_Continuous != null) return;
            string seedText = Environment.GetEnvironmentVariable("TOUCHDOWN_CONFORMANCE_SEED");
            s_Seed = string.IsNullOrEmpty(seedText) ? FixedSeed
                : seedText == "random" ? Environment.TickCount & int.MaxValue
                : int.Parse(seedText, CultureInfo.InvariantCulture);
            string countText = Environment.GetEnvironmentVariable("TOUCHDOWN_CONFORMANCE_SCENES");
            int scenes = string.IsNullOrEmpty(countText) ? k_DefaultScenes : int.Parse(countText, CultureInfo.InvariantCulture);

            var continuous = new ModeReport(CollisionDetection.Continuous);
            var discrete = new ModeReport(CollisionDetection.Discrete);
            var clock = Stopwatch.StartNew();
            for (int i = 0; i < scenes; i++)
            {
                Scene scene = SceneGenerator.Make(s_Seed, i);
                ReferenceWorld world = BodyMapping.World(scene);
                continuous.Add(scene, Box2DTruth.Run(scene, true), Prediction.Run(scene, world, CollisionDetection.Continuous), s_Seed);
                discrete.Add(scene, Box2DTruth.Run(scene, false), Prediction.Run(scene, world, CollisionDetection.Discrete), s_Seed);
            }
            s_Continuous = continuous;
            s_Discrete = discrete;
            TestContext.Progress.WriteLine(Report(clock.Elapsed.TotalSeconds));
            foreach (ModeReport report in new[] { continuous, discrete })
                foreach (string failure in report.Failures)
                    TestContext.Progress.WriteLine(report.Mode + " disagreement, " + failure);
        }

        static string Report(double seconds) =>
            $"Box2D 2.4.1 conformance: seed {s_Seed}, {s_Continuous.Scenes} scenes per mode, {seconds:F1} s\n"
            + ModeReport.Header + "\n" + s_Continuous.Row() + "\n" + s_Discrete.Row() + "\n"
            + "Targets: Continuous hit ≥ 99.5 %, step-exact ≥ 99.5 %, TOI time median ≤ 0.2 ms and p95 ≤ 1 ms, point p95 ≤ 12 mm; "
            + "Discrete hit ≥ 99 %, step-exact ≥ 99 %.";

        static void Require(ModeReport report, bool ok, string what) =>
            Assert.That(ok, Is.True, $"{report.Mode}: {what} (seed {s_Seed}; rerun with TOUCHDOWN_CONFORMANCE_SEED={s_Seed})\n"
                + string.Join("\n", report.Failures));

        /// <summary>Enough scenes land for the shares to mean something, in both modes and both Box2D phases.</summary>
        [Test]
        public void Scenes_CoverLandingsInBothPhases()
        {
            Assert.That(s_Continuous.Scenes, Is.GreaterThanOrEqualTo(Math.Min(k_DefaultScenes, s_Continuous.Scenes)));
            Assert.That(s_Continuous.TruthLandings, Is.GreaterThan(s_Continuous.Scenes / 2), "most scenes land");
            Assert.That(s_Continuous.ToiLandings, Is.GreaterThan(0).And.LessThan(s_Continuous.TruthLandings), "both phases occur");
            Assert.That(s_Discrete.TruthLandings, Is.LessThan(s_Continuous.TruthLandings), "discrete bodies pass through some thin edges");
        }

        /// <summary>Continuous: the same contacts, in the same step, at the time b2TimeOfImpact gives, at the manifold's point.</summary>
        [Test]
        public void Continuous_MeetsTargets()
        {
            ModeReport r = s_Continuous;
            Require(r, r.HitAgreement >= 0.995, $"hit agreement {r.HitAgreement:P2} < 99.5 %");
            Require(r, r.StepExactShare >= 0.995, $"step-exact {r.StepExactShare:P2} < 99.5 %");
            Require(r, ModeReport.Quantile(r.ToiTimeErrors, 0.5) <= 0.2, $"time error median {ModeReport.Quantile(r.ToiTimeErrors, 0.5):F3} ms > 0.2 ms");
            Require(r, ModeReport.Quantile(r.ToiTimeErrors, 0.95) <= 1.0, $"time error p95 {ModeReport.Quantile(r.ToiTimeErrors, 0.95):F3} ms > 1 ms");
            Require(r, ModeReport.Quantile(r.PointErrors, 0.95) <= 12.0, $"point error p95 {ModeReport.Quantile(r.PointErrors, 0.95):F2} mm > 12 mm");
        }

        /// <summary>Discrete: the same contacts (including passing through thin edges), in the same step.</summary>
        [Test]
        public void Discrete_MeetsTargets()
        {
            ModeReport r = s_Discrete;
            Require(r, r.HitAgreement >= 0.99, $"hit agreement {r.HitAgreement:P2} < 99 %");
            Require(r, r.StepExactShare >= 0.99, $"step-exact {r.StepExactShare:P2} < 99 %");
        }
    }
}
