using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>Contact sequences against closed forms: a ball dropped on flat ground, slopes with friction, limits and statuses.</summary>
    public class BounceSolverTests
    {
        const float k_G = 9.81f;
        static readonly Vector2 k_Gravity = new Vector2(0f, -k_G);

        static ReferenceWorld Flat(out int id)
        {
            var world = new ReferenceWorld();
            id = world.AddBox(new Vector2(0f, -5f), new Vector2(400f, 10f), 0f);
            return world;
        }

        static PredictionSettings Settings(MotionModel model, CollisionDetection detection = CollisionDetection.Continuous)
        {
            var s = PredictionSettings.Default;
            s.Model = model;
            s.CollisionDetection = detection;
            s.TimeStep = 0.01f;
            s.MaxTime = 30f;
            s.MaxSteps = 100_000;
            return s;
        }

        static BounceResult Run(ReferenceWorld world, ProbeShape probe, LaunchState launch, PredictionSettings settings,
            BounceSettings bounce, SurfaceMaterial surface, BounceContact[] contacts)
        {
            var caster = new ReferenceCaster(world, probe);
            var materials = SurfaceMaterialTable.Uniform(surface);
            return BounceSolver.Predict(launch, settings, bounce, ref caster, ref materials, contacts);
        }

        static BounceSettings Bouncy(float e, int contacts)
        {
            var b = BounceSettings.Default;
            b.MaxContacts = contacts;
            b.BodyMaterial = new SurfaceMaterial(0.4f, e);
            return b;
        }

        /// <summary>
        /// Each contact of a fixed-step sequence on the flat ground (top at y = 0) is registered in the step, at the time and
        /// place Box2D's rule gives (<see cref="Reference.Box2DOnFlatGround"/>, from scratch in double) for the flight that
        /// starts where and how the previous contact left the body; the contact is resolved in that same step.
        /// </summary>
        static void AssertRegisteredByTheEngineRule(BounceContact[] contacts, int count, in LaunchState launch, in PredictionSettings settings, float radius)
        {
            double h = settings.FixedDeltaTime;
            bool continuous = settings.CollisionDetection == CollisionDetection.Continuous;
            Vector2 start = launch.Position, velocity = launch.Velocity;
            int stepsDone = 0;
            for (int k = 0; k < count; k++)
            {
                var engine = Reference.Box2DOnFlatGround(start, velocity, launch.Gravity * launch.GravityScale, h, launch.LinearDamping,
                    settings.ContactOffset, radius, 100_000, settings.MaxTranslationSpeed, continuous);
                bool timeOfImpact = engine.Time > (engine.Step - 1) * h + 1e-9; // the collide phase registers at (step − 1)·h
                BounceContact c = contacts[k];
                string which = $"contact {k + 1}";
                Assert.That(c.Contact.Step, Is.EqualTo(stepsDone + engine.Step), which);
                Assert.That(c.ResolvedStep, Is.EqualTo(c.Contact.Step), which);
                Assert.That(c.TimeOfImpact, Is.EqualTo(timeOfImpact), which);
                Assert.That(c.Contact.Time, Is.EqualTo(stepsDone * h + engine.Time).Within(1e-4), which);
                Assert.That(c.Contact.CenterOfMass.Y, Is.EqualTo(engine.Y).Within(1e-4), which);
                Assert.That(c.Contact.ImpactVelocity.Y, Is.EqualTo(engine.VY).Within(1e-3), which);
                start = c.PositionAfter;
                velocity = c.VelocityAfter;
                stepsDone = c.ResolvedStep;
            }
        }

        [TestCase(0.5f, 5.0f)]
        [TestCase(0.8f, 2.0f)]
        public void DroppedBall_Analytic_BouncesWithSpeedRatioEAndClosedFormTimes(float e, float height)
        {
            const float r = 0.25f;
            var contacts = new BounceContact[4];
            var launch = new LaunchState(new Vector2(0f, height + r), Vector2.Zero, k_Gravity);
            BounceResult result = Run(Flat(out _), ProbeShape.Circle(r), launch, Settings(MotionModel.Analytic), Bouncy(e, 4), SurfaceMaterial.Default, contacts);

            Assert.That(result.Status, Is.EqualTo(BounceStatus.MaxContacts));
            Assert.That(result.Count, Is.EqualTo(4));
            double v = Math.Sqrt(2.0 * k_G * height);
            double t = Math.Sqrt(2.0 * height / k_G);
            for (int k = 0; k < 4; k++)
            {
                Assert.That(contacts[k].Contact.ImpactVelocity.Y, Is.EqualTo(-v).Within(2e-3 * v), $"impact speed of contact {k + 1}");
                Assert.That(contacts[k].VelocityAfter.Y, Is.EqualTo(e * v).Within(2e-3 * v), $"speed after contact {k + 1}");
                Assert.That(contacts[k].Contact.Time, Is.EqualTo(t).Within(1e-3), $"time of contact {k + 1}");
                Assert.That(contacts[k].Contact.CenterOfMass.Y, Is.EqualTo(r).Within(1e-3));
                Assert.That(contacts[k].Bounced, Is.True);
                t += 2.0 * e * v / k_G; // the rebound flight up and down at speed e·v
                v *= e;
            }
        }

        [TestCase(CollisionDetection.Continuous)]
        [TestCase(CollisionDetection.Discrete)]
        public void DroppedBall_FixedStep_LeavesEachContactAtMinusETimesTheSolvedSpeed(CollisionDetection detection)
        {
            // Box2D solves the contact on the velocity of the resolving step: the touching step's (time of impact), or
            // the next step's after its gravity (h·g more). Either way the normal speed after is −e times it.
            const float e = 0.6f, h = 0.02f;
            var contacts = new BounceContact[3];
            var launch = new LaunchState(new Vector2(0f, 4.25f), Vector2.Zero, k_Gravity);
            BounceResult result = Run(Flat(out _), ProbeShape.Circle(0.25f), launch, Settings(MotionModel.FixedStep, detection), Bouncy(e, 3), SurfaceMaterial.Default, contacts);

            Assert.That(result.Count, Is.EqualTo(3));
            AssertRegisteredByTheEngineRule(contacts, 3, launch, Settings(MotionModel.FixedStep, detection), 0.25f);
            for (int k = 0; k < 3; k++)
            {
                BounceContact c = contacts[k];
                float solved = c.Contact.ImpactVelocity.Y - (c.TimeOfImpact ? 0f : h * k_G);
                Assert.That(c.VelocityAfter.Y, Is.EqualTo(-e * solved).Within(1e-4f), $"contact {k + 1}");
            }
            Assert.That(contacts[0].Contact.Time, Is.EqualTo(Math.Sqrt(2.0 * 4.0 / k_G)).Within(h), "first touch near the free-fall time");
        }

        [Test]
        public void SlowDrop_BelowTheBounceThreshold_ComesToRestAtTheFirstContact()
        {
            // From 3 cm the impact speed √(2·g·0.03) ≈ 0.77 m/s is below Unity's 1 m/s threshold: no bounce, whatever e.
            var contacts = new BounceContact[4];
            var launch = new LaunchState(new Vector2(0f, 0.28f), Vector2.Zero, k_Gravity);
            BounceResult result = Run(Flat(out _), ProbeShape.Circle(0.25f), launch, Settings(MotionModel.Analytic), Bouncy(0.9f, 4), SurfaceMaterial.Default, contacts);

            Assert.That(result.Status, Is.EqualTo(BounceStatus.AtRest));
            Assert.That(result.Count, Is.EqualTo(1));
            Assert.That(contacts[0].Bounced, Is.False);
            Assert.That(contacts[0].VelocityAfter.Length(), Is.LessThan(1e-4f));
        }

        [Test]
        public void BallOntoASlope_WithoutRestitution_SlidesWithTheFrictionClosedForm()
        {
            // 20° slope through the origin; the ball comes straight down. No bounce (e = 0): the normal speed is cancelled,
            // Pₙ = |vₙ|, and the speed along the slope drops by μ·Pₙ.
            const float mu = 0.1f;
            double a = 20.0 * Math.PI / 180.0;
            var world = new ReferenceWorld();
            world.AddBox(new Vector2((float)Math.Sin(a), (float)-Math.Cos(a)) * 5f, new Vector2(400f, 10f), 20f);
            var contacts = new BounceContact[2];
            var bounce = BounceSettings.Default;
            bounce.BodyMaterial = new SurfaceMaterial(mu, 0f);
            var launch = new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity);
            BounceResult result = Run(world, ProbeShape.Circle(0.25f), launch, Settings(MotionModel.Analytic), bounce, new SurfaceMaterial(mu, 0f), contacts);

            Assert.That(result.Status, Is.EqualTo(BounceStatus.Sliding));
            Vector2 v = contacts[0].Contact.ImpactVelocity;
            var n = new Vector2((float)-Math.Sin(a), (float)Math.Cos(a));
            var downhill = new Vector2((float)-Math.Cos(a), (float)-Math.Sin(a));
            float vn = -Vector2.Dot(v, n), vt = Vector2.Dot(v, downhill);
            Assert.That(Vector2.Dot(contacts[0].VelocityAfter, n), Is.EqualTo(0f).Within(1e-4f));
            Assert.That(Vector2.Dot(contacts[0].VelocityAfter, downhill), Is.EqualTo(vt - mu * vn).Within(1e-3f));
            Assert.That(contacts[0].Friction, Is.EqualTo(mu).Within(1e-6f));
        }

        [Test]
        public void BallOntoASlope_HighFriction_ComesToRest()
        {
            // tan 20° ≈ 0.36 < μ = 1: the tangent impulse needed is below μ·Pₙ.
            double a = 20.0 * Math.PI / 180.0;
            var world = new ReferenceWorld();
            world.AddBox(new Vector2((float)Math.Sin(a), (float)-Math.Cos(a)) * 5f, new Vector2(400f, 10f), 20f);
            var contacts = new BounceContact[2];
            var bounce = BounceSettings.Default;
            bounce.BodyMaterial = new SurfaceMaterial(1f, 0f);
            var launch = new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity);
            BounceResult result = Run(world, ProbeShape.Circle(0.25f), launch, Settings(MotionModel.Analytic), bounce, new SurfaceMaterial(1f, 0f), contacts);
            Assert.That(result.Status, Is.EqualTo(BounceStatus.AtRest));
        }

        [Test]
        public void SurfaceMaterials_AreLookedUpBySurfaceId()
        {
            var world = new ReferenceWorld();
            int left = world.AddBox(new Vector2(-10f, -5f), new Vector2(20f, 10f), 0f);
            int right = world.AddBox(new Vector2(10f, -5f), new Vector2(20f, 10f), 0f);
            var byId = new SurfaceMaterial[right + 1];
            byId[left] = new SurfaceMaterial(0.4f, 0.9f);
            byId[right] = new SurfaceMaterial(0.4f, 0.1f);
            var materials = new SurfaceMaterialTable(byId, SurfaceMaterial.Default);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.25f));
            var contacts = new BounceContact[1];
            var bounce = Bouncy(0f, 1);
            BounceSolver.Predict(new LaunchState(new Vector2(5f, 3f), Vector2.Zero, k_Gravity), Settings(MotionModel.Analytic), bounce, ref caster, ref materials, contacts);
            Assert.That(contacts[0].Contact.SurfaceId, Is.EqualTo(right));
            Assert.That(contacts[0].Restitution, Is.EqualTo(0.1f));
            BounceSolver.Predict(new LaunchState(new Vector2(-5f, 3f), Vector2.Zero, k_Gravity), Settings(MotionModel.Analytic), bounce, ref caster, ref materials, contacts);
            Assert.That(contacts[0].Restitution, Is.EqualTo(0.9f));
        }

        [Test]
        public void SmallBuffer_IsFilledAndFlaggedTruncated()
        {
            var contacts = new BounceContact[2];
            var launch = new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity);
            BounceResult result = Run(Flat(out _), ProbeShape.Circle(0.25f), launch, Settings(MotionModel.FixedStep), Bouncy(0.8f, 5), SurfaceMaterial.Default, contacts);
            Assert.That(result.Status, Is.EqualTo(BounceStatus.BufferFull));
            Assert.That(result.Truncated, Is.True);
            Assert.That(result.Count, Is.EqualTo(2));
        }

        [Test]
        public void ShortTimeLimit_StopsInFlight()
        {
            var contacts = new BounceContact[5];
            var settings = Settings(MotionModel.FixedStep);
            settings.MaxTime = 1.2f; // first touch from 3 m at ≈ 0.74 s, the rebound lands at ≈ 1.9 s
            var launch = new LaunchState(new Vector2(0f, 3.25f), Vector2.Zero, k_Gravity);
            BounceResult result = Run(Flat(out _), ProbeShape.Circle(0.25f), launch, settings, Bouncy(0.8f, 5), SurfaceMaterial.Default, contacts);
            Assert.That(result.Status, Is.EqualTo(BounceStatus.TimeLimit));
            Assert.That(result.Count, Is.EqualTo(1));
            Assert.That(result.EndTime, Is.EqualTo(1.2f).Within(0.02f));
        }

        [Test]
        public void BadInput_GivesAStatusWithoutCasting()
        {
            var contacts = new BounceContact[2];
            var world = Flat(out _);
            var launch = new LaunchState(new Vector2(0f, 3f), Vector2.Zero, k_Gravity);
            var bounce = Bouncy(0.5f, 0);
            Assert.That(Run(world, ProbeShape.Circle(0.25f), launch, Settings(MotionModel.FixedStep), bounce, SurfaceMaterial.Default, contacts).Status,
                Is.EqualTo(BounceStatus.InvalidSettings));
            bounce = Bouncy(float.NaN, 2);
            Assert.That(Run(world, ProbeShape.Circle(0.25f), launch, Settings(MotionModel.FixedStep), bounce, SurfaceMaterial.Default, contacts).Status,
                Is.EqualTo(BounceStatus.InvalidSettings));
            var nan = new LaunchState(new Vector2(float.NaN, 3f), Vector2.Zero, k_Gravity);
            BounceResult bad = Run(world, ProbeShape.Circle(0.25f), nan, Settings(MotionModel.FixedStep), Bouncy(0.5f, 2), SurfaceMaterial.Default, contacts);
            Assert.That(bad.Status, Is.EqualTo(BounceStatus.InvalidLaunch));
            Assert.That(bad.CastCount, Is.EqualTo(0));
            BounceResult invalidSurface = Run(world, ProbeShape.Circle(0.25f), launch, Settings(MotionModel.FixedStep), Bouncy(0.5f, 2), new SurfaceMaterial(-1f, 0f), contacts);
            Assert.That(invalidSurface.Status, Is.EqualTo(BounceStatus.InvalidSettings));
            Assert.That(invalidSurface.Count, Is.EqualTo(0));
        }

        [Test]
        public void Path_RunsThroughEveryTouch_AndIsCutCleanlyWhenFull()
        {
            var world = Flat(out _);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.25f));
            var materials = SurfaceMaterialTable.Uniform(SurfaceMaterial.Default);
            var still = new StaticSurfaces();
            var contacts = new BounceContact[3];
            var path = new Vector2[400];
            var launch = new LaunchState(new Vector2(0f, 3f), new Vector2(1f, 0f), k_Gravity);
            BounceResult result = BounceSolver.Predict(launch, Settings(MotionModel.FixedStep), Bouncy(0.7f, 3), ref caster, ref materials, ref still,
                contacts, path, out int count, out bool truncated);

            Assert.That(result.Count, Is.EqualTo(3));
            Assert.That(truncated, Is.False);
            Assert.That(path[0], Is.EqualTo(launch.Position));
            int previous = 0;
            for (int k = 0; k < 3; k++)
            {
                Assert.That(contacts[k].PathIndex, Is.GreaterThan(previous), $"contact {k + 1}");
                Assert.That(path[contacts[k].PathIndex], Is.EqualTo(contacts[k].Contact.CenterOfMass), $"contact {k + 1}");
                previous = contacts[k].PathIndex;
            }
            Assert.That(count, Is.EqualTo(contacts[2].PathIndex + 1), "the path ends at the last touch");
            AssertRegisteredByTheEngineRule(contacts, 3, launch, Settings(MotionModel.FixedStep), 0.25f); // so the touches on the path are the engine's

            var small = new Vector2[10];
            BounceSolver.Predict(launch, Settings(MotionModel.FixedStep), Bouncy(0.7f, 3), ref caster, ref materials, ref still,
                contacts, small, out int smallCount, out bool smallTruncated);
            Assert.That(smallTruncated, Is.True);
            Assert.That(smallCount, Is.EqualTo(10));
            Assert.That(contacts[0].PathIndex, Is.EqualTo(-1), "a touch past the end of the buffer has no index");
        }

        [Test]
        public void Predict_DoesNotAllocate()
        {
            var world = Flat(out _);
            var caster = new ReferenceCaster(world, ProbeShape.Circle(0.25f));
            var materials = SurfaceMaterialTable.Uniform(SurfaceMaterial.Default);
            var contacts = new BounceContact[8];
            var settings = Settings(MotionModel.FixedStep);
            var bounce = Bouncy(0.9f, 8); // from 3 m every impact of the first 8 is above 7.3·0.9⁷ ≈ 3.5 m/s: all bounce, well above the threshold
            var launch = new LaunchState(new Vector2(0f, 3f), new Vector2(1f, 0f), k_Gravity);
            BounceSolver.Predict(launch, settings, bounce, ref caster, ref materials, contacts); // warm-up (index build, JIT)
            long before = GC.GetAllocatedBytesForCurrentThread();
            BounceResult result = BounceSolver.Predict(launch, settings, bounce, ref caster, ref materials, contacts);
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            Assert.That(result.Count, Is.EqualTo(8));
            Assert.That(allocated, Is.EqualTo(0L));
        }
    }
}
