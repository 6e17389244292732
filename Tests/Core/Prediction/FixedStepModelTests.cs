using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>The engine-exact model against an independent double-precision iteration of Box2D's recurrence and its closed form.</summary>
    public class FixedStepModelTests
    {
        const float k_H = 0.02f;
        const float k_Skin = 0.01f;
        static readonly Vector2 k_Gravity = new Vector2(0f, -9.81f);

        static PredictionSettings Settings(int maxSteps = 2000)
        {
            var s = PredictionSettings.Default;
            s.FixedDeltaTime = k_H;
            s.ContactOffset = k_Skin;
            s.MaxSteps = maxSteps;
            s.MaxTime = 60f;
            return s;
        }

        static SegmentTestWorld Flat(float y = 0f)
        {
            var w = new SegmentTestWorld();
            w.Add(new Vector2(-1000f, y), new Vector2(1000f, y));
            return w;
        }

        static IEnumerable<TestCaseData> Flights()
        {
            yield return new TestCaseData(new Vector2(0f, 2f), Vector2.Zero, 1f, 0f).SetName("FixedStep_DropFrom2m_MatchesBox2DRecurrence");
            yield return new TestCaseData(new Vector2(0f, 0.5f), new Vector2(3f, 10f), 1f, 0f).SetName("FixedStep_HighJump_MatchesBox2DRecurrence");
            yield return new TestCaseData(new Vector2(0f, 1f), new Vector2(2f, 5f), 3f, 0f).SetName("FixedStep_GravityScale3_MatchesBox2DRecurrence");
            yield return new TestCaseData(new Vector2(0f, 1f), new Vector2(2f, 5f), 1f, 0.5f).SetName("FixedStep_Damping0.5_MatchesBox2DRecurrence");
            yield return new TestCaseData(new Vector2(0f, 20f), new Vector2(1f, 0f), 1f, 3f).SetName("FixedStep_Damping3LongFall_MatchesBox2DRecurrence");
        }

        [TestCaseSource(nameof(Flights))]
        public void FixedStep_FlatGround_StepAndTimeMatchRecurrence(Vector2 p0, Vector2 v0, float gravityScale, float damping)
        {
            var expected = Reference.Box2DOnFlatGround(p0, v0, k_Gravity * gravityScale, k_H, damping, k_Skin, 0.0, 2000);
            var caster = new SegmentTestCaster(Flat());
            var result = LandingSolver.Predict(new LaunchState(p0, v0, k_Gravity, gravityScale, damping), Settings(), ref caster);

            Assert.That(result.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(result.Step, Is.EqualTo(expected.Step), "the physics step in which Box2D registers the contact");
            Assert.That(result.Time, Is.EqualTo(expected.Time).Within(2e-5));
            Assert.That(result.CenterOfMass.X, Is.EqualTo(expected.X).Within(1e-3));
            Assert.That(result.CenterOfMass.Y, Is.EqualTo(expected.Y).Within(1e-4), "the TOI stop height, or the pose the collide phase sees");
            Assert.That(result.ImpactVelocity.Y, Is.EqualTo(expected.VY).Within(1e-3));
        }

        [Test]
        public void Integrator_NoDamping_LiesOnParabolaLaunchedWithHalfStepCorrection()
        {
            var p0 = new Vector2(1f, 2f);
            var v0 = new Vector2(4f, 7f);
            var integrator = new FixedStepIntegrator(new LaunchState(p0, v0, k_Gravity), Settings());
            var hook = new NoExtraAcceleration();
            for (int n = 1; n <= 100; n++)
            {
                integrator.Step(ref hook);
                double t = n * (double)k_H;
                // p_n = p0 + t·(v0 + g·h/2) + g·t²/2
                double x = p0.X + t * v0.X;
                double y = p0.Y + t * (v0.Y + k_Gravity.Y * k_H / 2) + k_Gravity.Y * t * t / 2;
                Assert.That(integrator.Position.X, Is.EqualTo(x).Within(1e-4), $"x after step {n}");
                Assert.That(integrator.Position.Y, Is.EqualTo(y).Within(2e-4), $"y after step {n}");
            }
        }

        [Test]
        public void Integrator_OneStepFromRest_AppliesGravityThenDamping()
        {
            const float damping = 2f;
            var integrator = new FixedStepIntegrator(new LaunchState(Vector2.Zero, Vector2.Zero, k_Gravity, 1f, damping), Settings());
            var hook = new NoExtraAcceleration();
            integrator.Step(ref hook);
            double v = -9.81 * k_H / (1 + k_H * damping); // gravity first, then the Padé damping factor
            Assert.That(integrator.Velocity.Y, Is.EqualTo(v).Within(1e-7));
            Assert.That(integrator.Position.Y, Is.EqualTo(k_H * v).Within(1e-8), "symplectic: the new velocity moves the body");
        }

        [Test]
        public void FixedStep_FasterThanTranslationCap_MovesCapTimesStepPerStep()
        {
            // 300 m/s down with a 100 m/s cap at h = 0.02: exactly 2 m per step, so 20 m takes 10 steps.
            var caster = new SegmentTestCaster(Flat());
            var result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 20f), new Vector2(0f, -300f), k_Gravity), Settings(), ref caster);
            // Step 10 ends exactly on the ground, below the TOI target T = max(slop, skin − 3·slop) = 0.005: stopped at T.
            Assert.That(result.Step, Is.EqualTo(10));
            Assert.That(result.Time, Is.EqualTo((9 + (2.0 - Reference.LinearSlop) / 2.0) * k_H).Within(1e-5));
            Assert.That(result.ImpactVelocity.Y, Is.EqualTo(-100f).Within(1e-3), "the cap scales the velocity itself, so it persists");
        }

        [Test]
        public void FixedStep_TerminalSpeed_CapsFallSpeed()
        {
            var settings = Settings();
            settings.TerminalSpeed = 5f;
            var caster = new SegmentTestCaster(Flat());
            var result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 30f), Vector2.Zero, k_Gravity), settings, ref caster);
            Assert.That(result.ImpactVelocity.Y, Is.EqualTo(-5f).Within(1e-5));
            // Independent: speed after n steps is min(n·g·h, 5); the height fallen is h·Σ speeds.
            double y = 30;
            int n = 0, step = 0;
            double time = double.NaN;
            while (double.IsNaN(time))
            {
                n++;
                double v = Math.Min(n * 9.81 * k_H, 5.0);
                double next = y - k_H * v;
                if (Reference.Box2DRegisters(n, y, next, k_Skin, out step, out double f, out _)) time = (n - 1 + f) * k_H;
                y = next;
            }
            Assert.That(result.Step, Is.EqualTo(step));
            Assert.That(result.Time, Is.EqualTo(time).Within(1e-4));
        }

        [Test]
        public void FixedStep_RiseAndFallMultipliers_MatchIndependentRecurrence()
        {
            var settings = Settings();
            settings.RiseGravityMultiplier = 0.5f;
            settings.FallGravityMultiplier = 2.5f;
            double y = 0.5, vy = 8;
            int n = 0, step = 0;
            double time = double.NaN;
            while (double.IsNaN(time) && n < 1000)
            {
                n++;
                double multiplier = vy > 0 ? 0.5 : 2.5; // rising means moving against gravity
                vy += k_H * -9.81 * multiplier;
                double next = y + k_H * vy;
                if (Reference.Box2DRegisters(n, y, next, k_Skin, out step, out double f, out _)) time = (n - 1 + f) * k_H;
                y = next;
            }
            var caster = new SegmentTestCaster(Flat());
            var result = LandingSolver.Predict(new LaunchState(new Vector2(0f, 0.5f), new Vector2(1f, 8f), k_Gravity), settings, ref caster);
            Assert.That(result.Step, Is.EqualTo(step));
            Assert.That(result.Time, Is.EqualTo(time).Within(1e-4));
        }

        struct ConstantWind : IAccelerationHook
        {
            public Vector2 Acceleration;
            public int Calls;
            public Vector2 GetAcceleration(float time, Vector2 position, Vector2 velocity)
            {
                Calls++;
                return Acceleration;
            }
        }

        [Test]
        public void FixedStep_AccelerationHook_IsAddedToGravityEveryStep()
        {
            var hook = new ConstantWind { Acceleration = new Vector2(2f, 0f) };
            var caster = new SegmentTestCaster(Flat());
            var launch = new LaunchState(new Vector2(0f, 3f), new Vector2(1f, 2f), k_Gravity);
            var result = LandingSolver.Predict(launch, Settings(), ref caster, ref hook, Span<Vector2>.Empty, out _, out _);
            var expected = Reference.Box2DOnFlatGround(launch.Position, launch.Velocity, k_Gravity + new Vector2(2f, 0f), k_H, 0, k_Skin, 0, 2000);
            Assert.That(result.Step, Is.EqualTo(expected.Step));
            Assert.That(result.CenterOfMass.X, Is.EqualTo(expected.X).Within(1e-3));
            Assert.That(hook.Calls, Is.GreaterThanOrEqualTo(expected.Step), "the hook is used in place (by ref), once per simulated step");
        }

        [Test]
        public void FixedStep_BlockCasting_EqualsCastingEveryStepWithFewerCasts()
        {
            // A 3 s flight over uneven ground: the per-step loop below casts every segment itself.
            var world = new SegmentTestWorld();
            world.AddChain(new Vector2(-5f, 0f), new Vector2(4f, 0f), new Vector2(8f, 1.5f), new Vector2(12f, -2f), new Vector2(40f, -2f));
            var launch = new LaunchState(new Vector2(0f, 1f), new Vector2(3f, 13f), k_Gravity);
            var settings = Settings();

            int step = PerStepLoop.FirstContact(world, launch, settings, out CastHit expected, out int perStepCasts);

            var caster = new SegmentTestCaster(world);
            var result = LandingSolver.Predict(launch, settings, ref caster);
            Assert.That(result.Step, Is.EqualTo(step));
            Assert.That(Vector2.Distance(result.Point, expected.Point), Is.LessThan(1e-4f));
            Assert.That(result.CastCount, Is.EqualTo(caster.Casts));
            Assert.That(result.CastCount * 4, Is.LessThanOrEqualTo(perStepCasts), $"{result.CastCount} casts vs {perStepCasts} per-step casts");
        }
    }
}
