using System;
using System.Collections.Generic;
using System.Numerics;
using CsCheck;
using NUnit.Framework;
using Touchdown.Tests;

namespace Touchdown.Properties
{
    /// <summary>
    /// Metamorphic properties on random scenes: moving, turning or mirroring the whole problem moves, turns or mirrors the
    /// answer (<see cref="Correspondence"/> says which contacts are too ill-conditioned to compare, and the tests bound how
    /// many are skipped), and raising flat ground never makes a drop land later.
    /// </summary>
    public class MetamorphicProperties
    {
        const long k_Iterations = 6_000;

        static readonly Gen<Vector2> s_Offset = EdgeValues.Pick(
            (3, Gen.Select(Gen.Float[-100f, 100f], Gen.Float[-100f, 100f], (x, y) => new Vector2(x, y))),
            (1, Gen.Select(Gen.Int[-64, 64], Gen.Int[-64, 64], (x, y) => new Vector2(x * 16f, y * 16f))));

        static readonly Gen<float> s_Degrees = EdgeValues.Pick((3, Gen.Float[-180f, 180f]), (1, Gen.OneOf(90f, 180f, -90f)));

        static void AssertCoverage(Correspondence c, long iterations, string name)
        {
            TestContext.Progress.WriteLine(name + ": compared " + c.Compared + " (landed " + c.Landed + "), skipped as ill-conditioned " + c.Skipped + ": " + c.SkipReasons());
            Assert.That(c.Compared + c.Skipped, Is.GreaterThanOrEqualTo(iterations));
            Assert.That(c.Skipped, Is.LessThan(iterations * 3 / 10), "too many pairs skipped: the property would hold vacuously");
            Assert.That(c.Landed, Is.GreaterThan(iterations / 2), "too few landings compared");
        }

        [Test]
        public void Predict_SceneAndStartTranslated_TranslatesTheResult()
        {
            long n = PropertyRun.Iterations(k_Iterations);
            var c = new Correspondence();
            var gen = Gen.Select(ScenarioGen.Any(false), s_Offset);
            PropertyRun.Sample(gen, x =>
            {
                Scenario moved = x.Item1.Translated(x.Item2);
                c.Check(x.Item1, x.Item1.Run(), moved, moved.Run(), p => p + x.Item2, v => v);
            }, n, x => x.Item1 + "\n  offset " + SceneShape.Format(x.Item2));
            AssertCoverage(c, n, nameof(Predict_SceneAndStartTranslated_TranslatesTheResult));
        }

        [Test]
        public void Predict_GravityVelocityAndSceneRotated_RotatesTheResult()
        {
            long n = PropertyRun.Iterations(k_Iterations);
            var c = new Correspondence();
            var gen = Gen.Select(ScenarioGen.Any(true), s_Degrees);
            PropertyRun.Sample(gen, x =>
            {
                Scenario turned = x.Item1.Rotated(x.Item2);
                Vector2 pivot = x.Item1.Launch.Position;
                c.Check(x.Item1, x.Item1.Run(), turned, turned.Run(),
                    p => pivot + Reference.Rotate(p - pivot, x.Item2), v => Reference.Rotate(v, x.Item2));
            }, n, x => x.Item1 + "\n  degrees " + x.Item2.ToString("R"));
            AssertCoverage(c, n, nameof(Predict_GravityVelocityAndSceneRotated_RotatesTheResult));
        }

        [Test]
        public void Predict_SceneAndLaunchMirroredInX_MirrorsTheResult()
        {
            long n = PropertyRun.Iterations(k_Iterations);
            var c = new Correspondence();
            PropertyRun.Sample(ScenarioGen.Any(false), s =>
            {
                Scenario mirrored = s.MirroredX();
                c.Check(s, s.Run(), mirrored, mirrored.Run(), Scenario.Mirror, Scenario.Mirror);
            }, n, s => s.ToString());
            AssertCoverage(c, n, nameof(Predict_SceneAndLaunchMirroredInX_MirrorsTheResult));
        }

        /// <summary>A drop onto flat ground across gravity at two depths: the raised ground is still below the probe at launch.</summary>
        static readonly Gen<(Scenario Lower, Scenario Raised)> s_Drop =
            from launch in ScenarioGen.Launch
            from settings in ScenarioGen.Settings
            from reference in Gen.Bool
            from probe in ScenarioGen.Probe(1f, false)
            from oneSided in Gen.Bool
            from depth in Gen.Float[0.2f, 20f]
            from raise in Gen.Float[0.001f, 1f]
            select Drop(launch, settings, reference, probe, oneSided, depth, raise);

        static (Scenario, Scenario) Drop(LaunchState launch, PredictionSettings settings, bool reference, ProbeShape probe, bool oneSided, float depth, float raise)
        {
            // Clearance the raised ground keeps from the probe at launch: its largest extent, the skin, and a margin.
            float extent = !reference ? 0f : probe.Kind == CastShape.Box ? 0.5f * probe.Size.Length() : Math.Max(probe.Radius, 0.5f * probe.Size.Y);
            float clearance = extent + settings.ContactOffset + 0.05f;
            float lower = clearance + depth;
            float raised = lower - raise * depth;
            return (Ground(launch, settings, reference, probe, oneSided, lower), Ground(launch, settings, reference, probe, oneSided, raised));
        }

        static Scenario Ground(LaunchState launch, PredictionSettings settings, bool reference, ProbeShape probe, bool oneSided, float depth)
        {
            Vector2 down = SceneGen.DownOf(launch), across = new Vector2(-down.Y, down.X);
            Vector2 centre = launch.Position + depth * down;
            var shape = new SceneShape(oneSided ? SceneShapeKind.OneSidedSegment : SceneShapeKind.Segment, centre - 1000f * across, centre + 1000f * across, 0f);
            return new Scenario
            {
                Launch = launch, Settings = settings, Probe = probe,
                Caster = reference ? CasterChoice.Reference : CasterChoice.SegmentTest,
                Scene = new Scene(new List<SceneShape> { shape }),
            };
        }

        [Test]
        public void Predict_FlatGroundRaised_NeverLandsLater()
        {
            long n = PropertyRun.Iterations(k_Iterations);
            long lowerLanded = 0;
            PropertyRun.Sample(s_Drop, pair =>
            {
                LandingResult lower = pair.Lower.Run(), raised = pair.Raised.Run();
                if (lower.Status != LandingStatus.Landed)
                    return;
                System.Threading.Interlocked.Increment(ref lowerLanded);
                // Any continuous path from above both levels crosses the raised one first. The closed-form models are exact
                // to rounding; the analytic model's refinement puts each answer within its tolerance of the curve.
                PredictionSettings s = pair.Lower.Settings;
                double approach = Math.Max(Math.Abs(Vector2.Dot(lower.Normal, lower.ImpactVelocity)), 1e-3);
                double tolerance = (s.Model == MotionModel.Analytic ? 2 * s.RefinementTolerance / approach : 0) + 4 * 1.2e-7 * lower.Time;
                if (raised.Status != LandingStatus.Landed || raised.Time > lower.Time + tolerance)
                {
                    throw new PropertyViolation("raised ground landed later (tolerance " + tolerance + ")\n  lower:  " + ResultBits.Describe(lower)
                        + "\n  raised: " + ResultBits.Describe(raised));
                }
            }, n, pair => pair.Lower + "\n  raised scene:" + pair.Raised.Scene);
            TestContext.Progress.WriteLine(nameof(Predict_FlatGroundRaised_NeverLandsLater) + ": lower ground landed in " + lowerLanded + " of " + n);
            Assert.That(lowerLanded, Is.GreaterThan(n / 2), "too few drops landed for the property to mean much");
        }
    }
}
