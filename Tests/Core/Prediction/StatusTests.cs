using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>Every <see cref="LandingStatus"/> is reachable and bad input never throws.</summary>
    public class StatusTests
    {
        static readonly Vector2 k_Down = new Vector2(0f, -9.81f);

        struct NoProbeCaster : ISegmentCaster
        {
            public int Casts;
            public bool SupportsProbe => false;
            public bool Cast(in SweepQuery query, out CastHit hit) { Casts++; hit = default; return false; }
        }

        struct Thrust : IAccelerationHook
        {
            public Vector2 GetAcceleration(float time, Vector2 position, Vector2 velocity) => new Vector2(0f, 1f);
        }

        static SegmentTestWorld Flat()
        {
            var w = new SegmentTestWorld();
            w.Add(new Vector2(-1000f, 0f), new Vector2(1000f, 0f));
            return w;
        }

        static LandingResult Predict(LaunchState launch, PredictionSettings settings, SegmentTestWorld world = null)
        {
            var caster = new SegmentTestCaster(world ?? Flat());
            return LandingSolver.Predict(launch, settings, ref caster);
        }

        [Test]
        public void Default_IsNone()
        {
            Assert.That(default(LandingResult).Status, Is.EqualTo(LandingStatus.None));
            Assert.That(default(LandingResult).HasLanded, Is.False);
        }

        /// <summary>
        /// Casts an empty world costs by the documented block schedule (Documentation~/how-it-works.md, "Casting less"):
        /// blocks of 32 steps, the last one cut to the window, and one cast per clear block (a one-step block is its own
        /// exact cast). Counted here from that rule, not from the solver.
        /// </summary>
        static int ClearBlocks(int steps)
        {
            int blocks = 0;
            for (int done = 0, size = 32; done < steps;)
            {
                done += Math.Min(size, steps - done);
                blocks++;
            }
            return blocks;
        }

        [TestCase(MotionModel.FixedStep, 1, 1)]
        [TestCase(MotionModel.FixedStep, 3, 1)]
        [TestCase(MotionModel.FixedStep, 32, 1)]
        [TestCase(MotionModel.FixedStep, 33, 2)]
        [TestCase(MotionModel.FixedStep, 50, 2)]
        [TestCase(MotionModel.FixedStep, 500, 16)]
        [TestCase(MotionModel.Analytic, 50, 2)]
        [TestCase(MotionModel.Analytic, 500, 16)]
        public void EmptyWorld_IsNoLandingAfterOneCastPerBlock(MotionModel model, int steps, int blocks)
        {
            Assert.That(ClearBlocks(steps), Is.EqualTo(blocks), "the schedule itself: 32 steps a block");
            var settings = PredictionSettings.Default;
            settings.Model = model;
            settings.MaxSteps = steps;
            settings.MaxTime = PredictionLimits.MaxPredictionTime;
            var caster = new SegmentTestCaster(new SegmentTestWorld());
            var result = LandingSolver.Predict(new LaunchState(Vector2.Zero, Vector2.One, k_Down), settings, ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.NoLanding));
            Assert.That(result.CastCount, Is.EqualTo(blocks));
            Assert.That(caster.Casts, Is.EqualTo(blocks), "the count reported is the count spent");
        }

        [Test]
        public void EmptyWorldWithThePaperModel_CastsEveryChordOnce()
        {
            var settings = PredictionSettings.Default;
            settings.Model = MotionModel.Paper;
            settings.MaxSteps = 50;
            var result = Predict(new LaunchState(Vector2.Zero, Vector2.One, k_Down), settings, new SegmentTestWorld());
            Assert.That(result.Status, Is.EqualTo(LandingStatus.NoLanding));
            Assert.That(result.CastCount, Is.EqualTo(50));
        }

        [Test]
        public void MaxTime_StopsBeforeMaxSteps()
        {
            var settings = PredictionSettings.Default;
            settings.Model = MotionModel.Paper;
            settings.TimeStep = 0.1f;
            settings.MaxSteps = 1000;
            settings.MaxTime = 0.5f; // 5 steps
            var result = Predict(new LaunchState(new Vector2(0f, 100f), Vector2.Zero, k_Down), settings);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.NoLanding));
            Assert.That(result.CastCount, Is.EqualTo(5));
        }

        [Test]
        public void RestingWithinSkinAndPressingDown_IsStartedInside()
        {
            var result = Predict(new LaunchState(new Vector2(0f, 0.005f), new Vector2(0f, -1f), k_Down), PredictionSettings.Default);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.StartedInside));
            Assert.That(result.Time, Is.EqualTo(0f));
            Assert.That(result.Normal.Y, Is.EqualTo(1f).Within(1e-5));
        }

        [Test]
        public void JumpingOffTheGroundWithinSkin_IgnoresTheGroundBeingLeft()
        {
            // Truth by an independent double-precision run of Box2D's step (v += h·g, then y += h·v) from y0 = 0.005, inside
            // the 0.01 skin, rising at 5: the ground being left at the launch must not count, so the contact is the one on
            // the way down. Continuous mode stops the body where its separation is the TOI target T = max(0.005, S − 0.015)
            // = 0.005 (EngineContact, Documentation~/how-it-works.md), which a straight step crosses at a linear fraction.
            // The step falling through T must also reach T − 0.00125 (the TOI tolerance) for that phase to fire; checked.
            const double h = 0.02, g = -9.81, target = 0.005, tolerance = 0.00125;
            double y = 0.005, v = 5.0, previous = y, truth = double.NaN;
            int step = 0;
            for (int n = 1; n <= 500 && double.IsNaN(truth); n++)
            {
                v += h * g;
                y += h * v;
                if (v < 0.0 && y < target)
                {
                    Assert.That(y, Is.LessThan(target - tolerance), "the TOI phase fires in this step");
                    truth = (n - 1 + (previous - target) / (previous - y)) * h;
                    step = n; // continuous: the step whose sweep reaches the surface
                }
                previous = y;
            }

            var result = Predict(new LaunchState(new Vector2(0f, 0.005f), new Vector2(1f, 5f), k_Down), PredictionSettings.Default);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.TimeOfImpact, Is.True, "registered by the TOI phase, not the next collide phase");
            // 1e-4 s: float against double over 50 steps moves the crossing by about 1e-6 s; a step is 0.02 s.
            Assert.That(result.Time, Is.EqualTo(truth).Within(1e-4));
            Assert.That(result.Step, Is.EqualTo(step));
        }

        [Test]
        public void NoVelocityNoGravity_IsStationaryWithoutCasting()
        {
            var result = Predict(new LaunchState(new Vector2(0f, 1f), Vector2.Zero, Vector2.Zero), PredictionSettings.Default);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Stationary));
            Assert.That(result.CastCount, Is.EqualTo(0));
        }

        [Test]
        public void ZeroGravityMovingAway_IsNoLanding()
        {
            var result = Predict(new LaunchState(new Vector2(0f, 1f), new Vector2(0f, 1f), Vector2.Zero), PredictionSettings.Default);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.NoLanding));
        }

        [TestCase(float.NaN, 0f)]
        [TestCase(0f, float.PositiveInfinity)]
        [TestCase(0f, float.NegativeInfinity)]
        [TestCase(2e7f, 0f)]
        public void NonFiniteOrHugeVelocity_IsInvalidLaunch(float vx, float vy)
        {
            var result = Predict(new LaunchState(Vector2.Zero, new Vector2(vx, vy), k_Down), PredictionSettings.Default);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.InvalidLaunch));
            Assert.That(result.CastCount, Is.EqualTo(0));
        }

        [Test]
        public void NaNPositionGravityOrDamping_IsInvalidLaunch()
        {
            Assert.That(Predict(new LaunchState(new Vector2(float.NaN, 0f), Vector2.Zero, k_Down), PredictionSettings.Default).Status, Is.EqualTo(LandingStatus.InvalidLaunch));
            Assert.That(Predict(new LaunchState(Vector2.Zero, Vector2.Zero, new Vector2(0f, float.NaN)), PredictionSettings.Default).Status, Is.EqualTo(LandingStatus.InvalidLaunch));
            Assert.That(Predict(new LaunchState(Vector2.Zero, Vector2.Zero, k_Down, float.PositiveInfinity), PredictionSettings.Default).Status, Is.EqualTo(LandingStatus.InvalidLaunch));
            Assert.That(Predict(new LaunchState(Vector2.Zero, Vector2.Zero, k_Down, 1f, -1f), PredictionSettings.Default).Status, Is.EqualTo(LandingStatus.InvalidLaunch));
        }

        [TestCase(0f)]
        [TestCase(-0.02f)]
        [TestCase(float.NaN)]
        [TestCase(5f)]
        public void BadFixedDeltaTime_IsInvalidSettings(float h)
        {
            var settings = PredictionSettings.Default;
            settings.FixedDeltaTime = h;
            Assert.That(settings.Validate(), Is.EqualTo(SettingsProblem.FixedDeltaTime));
            Assert.That(Predict(new LaunchState(new Vector2(0f, 1f), Vector2.Zero, k_Down), settings).Status, Is.EqualTo(LandingStatus.InvalidSettings));
        }

        [TestCase(0)]
        [TestCase(-5)]
        [TestCase(PredictionLimits.MaxSteps + 1)]
        [TestCase(int.MaxValue)]
        public void BadStepLimit_IsInvalidSettings(int steps)
        {
            var settings = PredictionSettings.Default;
            settings.MaxSteps = steps;
            Assert.That(settings.Validate(), Is.EqualTo(SettingsProblem.MaxSteps));
            Assert.That(Predict(new LaunchState(new Vector2(0f, 1f), Vector2.Zero, k_Down), settings).Status, Is.EqualTo(LandingStatus.InvalidSettings));
        }

        [Test]
        public void EachSettingsField_IsValidated()
        {
            void Expect(SettingsProblem problem, Action<PredictionSettingsBox> change)
            {
                var box = new PredictionSettingsBox { Value = PredictionSettings.Default };
                change(box);
                Assert.That(box.Value.Validate(), Is.EqualTo(problem));
            }
            Assert.That(PredictionSettings.Default.Validate(), Is.EqualTo(SettingsProblem.None));
            Expect(SettingsProblem.UnknownModel, b => b.Value.Model = (MotionModel)42);
            Expect(SettingsProblem.UnknownCollisionDetection, b => b.Value.CollisionDetection = (CollisionDetection)7);
            Expect(SettingsProblem.TimeStep, b => b.Value.TimeStep = 0f);
            Expect(SettingsProblem.MaxTime, b => b.Value.MaxTime = 0f);
            Expect(SettingsProblem.MaxTime, b => b.Value.MaxTime = PredictionLimits.MaxPredictionTime * 2f);
            Expect(SettingsProblem.ContactOffset, b => b.Value.ContactOffset = -0.01f);
            Expect(SettingsProblem.MaxTranslationSpeed, b => b.Value.MaxTranslationSpeed = 0f);
            Expect(SettingsProblem.MaxGroundAngle, b => b.Value.MaxGroundAngle = 95f);
            Expect(SettingsProblem.RefinementTolerance, b => b.Value.RefinementTolerance = 0f);
            Expect(SettingsProblem.TerminalSpeed, b => b.Value.TerminalSpeed = -1f);
            Expect(SettingsProblem.TerminalSpeed, b => b.Value.TerminalSpeed = float.NaN);
            Expect(SettingsProblem.None, b => b.Value.TerminalSpeed = float.PositiveInfinity);
            Expect(SettingsProblem.GravityMultiplier, b => b.Value.FallGravityMultiplier = -1f);
            Expect(SettingsProblem.GravityMultiplier, b => b.Value.RiseGravityMultiplier = float.NaN);
            Expect(SettingsProblem.MaxContacts, b => b.Value.MaxContacts = 0);
            Expect(SettingsProblem.MaxContacts, b => b.Value.MaxContacts = 1001);
            Expect(SettingsProblem.BounceThreshold, b => b.Value.BounceThreshold = -0.5f);
            Expect(SettingsProblem.BounceThreshold, b => b.Value.BounceThreshold = float.PositiveInfinity);
            Expect(SettingsProblem.BodyMaterial, b => b.Value.BodyMaterial = new SurfaceMaterial(float.NaN, 0f));
            Expect(SettingsProblem.BodyMaterial, b => b.Value.BodyMaterial = new SurfaceMaterial(0.4f, -1f));
        }

        [Test]
        public void BounceFields_AreIgnoredByASinglePredictionAndCheckedByBounces()
        {
            var settings = PredictionSettings.Default;
            settings.MaxContacts = 0;
            var launch = new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Down);

            Assert.That(settings.Validate(), Is.EqualTo(SettingsProblem.MaxContacts));
            Assert.That(Predict(launch, settings).Status, Is.EqualTo(LandingStatus.Landed), "a single prediction has no contacts to count");
            var caster = new SegmentTestCaster(Flat());
            var materials = new OneMaterial();
            BounceResult bounces = LandingSolver.PredictBounces(launch, settings, ref caster, ref materials, new BounceContact[4]);
            Assert.That(bounces.Status, Is.EqualTo(BounceStatus.InvalidSettings));
            Assert.That(bounces.CastCount, Is.EqualTo(0));
        }

        struct OneMaterial : ISurfaceMaterials
        {
            public SurfaceMaterial GetMaterial(int surfaceId) => SurfaceMaterial.Default;
        }

        [Test]
        public void TerminalSpeed_ZeroAndInfinity_BothMeanNoCap()
        {
            // A long fall: with no cap the speed grows as g·t, which any finite cap would stop.
            var launch = new LaunchState(new Vector2(0f, 200f), Vector2.Zero, k_Down);
            PredictionSettings none = PredictionSettings.Default, infinite = PredictionSettings.Default, capped = PredictionSettings.Default;
            infinite.TerminalSpeed = float.PositiveInfinity;
            capped.TerminalSpeed = 20f;

            LandingResult a = Predict(launch, none), b = Predict(launch, infinite), c = Predict(launch, capped);

            Assert.That(PredictionSettings.Default.TerminalSpeed, Is.EqualTo(0f), "the default is 'none'");
            Assert.That(a.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(a.Time, Is.EqualTo(b.Time), "0 and +∞ describe the same uncapped fall");
            Assert.That(a.ImpactVelocity, Is.EqualTo(b.ImpactVelocity));
            Assert.That(-a.ImpactVelocity.Y, Is.GreaterThan(50f), "uncapped: about √(2·9.81·200) ≈ 62.6");
            Assert.That(-c.ImpactVelocity.Y, Is.LessThanOrEqualTo(20f + 1e-3f), "a finite cap holds");
        }

        sealed class PredictionSettingsBox
        {
            public PredictionSettings Value;
        }

        [Test]
        public void HookWithAnalyticModel_IsInvalidSettings()
        {
            var settings = PredictionSettings.Default;
            settings.Model = MotionModel.Analytic;
            var caster = new SegmentTestCaster(Flat());
            var hook = new Thrust();
            var result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 1f), Vector2.Zero, k_Down), settings, ref caster, ref hook, Span<Vector2>.Empty, out _, out _);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.InvalidSettings));
        }

        [Test]
        public void CasterWithoutProbeSupport_IsUnsupportedProbeWithoutCasting()
        {
            var caster = new NoProbeCaster();
            var result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 1f), Vector2.Zero, k_Down), PredictionSettings.Default, ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.UnsupportedProbe));
            Assert.That(caster.Casts, Is.EqualTo(0));
        }

        [Test]
        public void FlyingPastTheWorldLimit_IsLeftWorld()
        {
            var settings = PredictionSettings.Default;
            settings.Model = MotionModel.Analytic;
            settings.TimeStep = 1f;
            settings.MaxSteps = 600;
            settings.MaxTime = 600f;
            var result = Predict(new LaunchState(Vector2.Zero, new Vector2(0f, 1e5f), Vector2.Zero), settings, new SegmentTestWorld());
            Assert.That(result.Status, Is.EqualTo(LandingStatus.LeftWorld));
        }

        struct TouchingAtStartCaster : ISegmentCaster
        {
            public bool SupportsProbe => true;
            public bool Cast(in SweepQuery query, out CastHit hit)
            {
                // A contact at fraction 0 that the caster does not flag as started inside.
                hit = new CastHit(query.Start, Vector2.UnitY, query.Start, 0f, 7, false);
                return true;
            }
        }

        [Test]
        public void ContactAtFractionZeroOnTheFirstSweep_IsStartedInsideAtTimeZero()
        {
            var caster = new TouchingAtStartCaster();
            var result = LandingSolver.Predict(new LaunchState(Vector2.Zero, new Vector2(0f, -1f), k_Down), PredictionSettings.Default, ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.StartedInside));
            Assert.That(result.Time, Is.EqualTo(0f));
            Assert.That(result.SurfaceId, Is.EqualTo(7));
        }

        [Test]
        public void TinyGravity_KeepsItsDirectionAndTerminalSpeed()
        {
            // |g| = 1e-30 squares to 0 in float; the controller must still see gravity's direction, so the terminal speed
            // 0.5 along it applies from the start: 1 unit down takes 2 s (not 1 s at the launch speed).
            var settings = PredictionSettings.Default;
            settings.Model = MotionModel.Analytic;
            settings.TerminalSpeed = 0.5f;
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-100f, -1f), new Vector2(100f, -1f));
            var result = Predict(new LaunchState(Vector2.Zero, new Vector2(0f, -1f), new Vector2(0f, -1e-30f)), settings, world);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Time, Is.EqualTo(2f).Within(1e-4));
            Assert.That(result.Surface, Is.EqualTo(SurfaceKind.Ground));
        }

        struct TinyNormalCaster : ISegmentCaster
        {
            public bool SupportsProbe => true;
            public bool Cast(in SweepQuery query, out CastHit hit)
            {
                // A valid direction at a denormal scale: squaring it in float loses precision.
                hit = new CastHit(query.End, new Vector2(-3e-20f, 1e-20f), query.End, 1f, 1, false);
                return true;
            }
        }

        [Test]
        public void DenormalNormalFromCaster_IsReportedAsAUnitVector()
        {
            var caster = new TinyNormalCaster();
            var result = LandingSolver.Predict(new LaunchState(Vector2.Zero, new Vector2(1f, 0f), k_Down), PredictionSettings.Default, ref caster);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Normal.Length(), Is.EqualTo(1f).Within(1e-6));
            Assert.That(result.Normal.X / result.Normal.Y, Is.EqualTo(-3f).Within(1e-5));
        }

        [Test]
        public void ContactBeyondTheWorldLimit_IsLeftWorld()
        {
            // The body falls one unit per step onto y = −1e7 (exactly at the limit), where the skin reaches a floor one unit
            // beyond it: the engine registers that pose (the next step's collide phase), with a contact point outside the limit.
            var settings = PredictionSettings.Default;
            settings.ContactOffset = 1f;
            var world = new SegmentTestWorld();
            world.Add(new Vector2(-1f, -10000001f), new Vector2(1f, -10000001f));
            var result = Predict(new LaunchState(new Vector2(0f, -9999997f), new Vector2(0f, -50f), Vector2.Zero), settings, world);
            Assert.That(result.Status, Is.EqualTo(LandingStatus.LeftWorld));
        }

        [Test]
        public void LandingStatus_HasNineValues_EachReachedByATestAbove()
        {
            // A tripwire, not a proof: a new status fails this until a test that reaches it is added above and the count raised.
            Assert.That(Enum.GetValues(typeof(LandingStatus)).Length, Is.EqualTo(9));
        }
    }
}
