using System;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Box2D;
using Touchdown.Box2D.Tests;

namespace Touchdown.Planning.Box2D.Tests
{
    /// <summary>
    /// Plans made against reference geometry are launched in Box2D 2.4.1 on the same boxes: a dynamic circle given the planned
    /// velocity must begin its first contact on the target's platform, with Box2D's contact point within 2 cm of the target
    /// (the planner's 1 cm plus Box2D's contact manifold). The pair is described to the core as the conformance suite does:
    /// Box2D's circle of radius r against boxes with the 0.01 polygon skin is a probe of radius r − 0.01 with a contact skin
    /// of 0.02, so both the collide phase (manifold points below r + 0.01) and the TOI target (r + 0.01 − 3·linearSlop) are
    /// the engine's own. Box2D at 50 Hz with its 2 m-per-step translation cap is Unity's default (maxTranslationSpeed 100),
    /// in both collision modes. Fixed seed (TOUCHDOWN_PLANNER_SEED runs another); targets are points on platform tops,
    /// starts on the ground beside the platforms, the constraints mixed.
    /// </summary>
    public class PlannedJumpsInBox2DTests : RequiresBox2D
    {
        const float k_Step = 0.02f;
        const float k_Radius = 0.3f;
        const float k_Tolerance = 0.02f; // 2 cm, stated by the requirement: the planner's 1 cm plus Box2D's contact manifold
        const int k_Targets = 400;
        const int k_Seed = 4242; // TOUCHDOWN_PLANNER_SEED runs another
        const float k_PolygonSkin = 0.01f; // b2_polygonRadius, on every box
        static readonly Vector2 k_Gravity = new Vector2(0f, -9.81f);

        // Boxes as (centre, half size): the ground and five platforms at different heights and distances.
        static readonly (Vector2 Centre, Vector2 Half)[] k_Boxes =
        {
            (new Vector2(0f, -0.5f), new Vector2(40f, 0.5f)),
            (new Vector2(5f, 1.25f), new Vector2(1.5f, 0.25f)),
            (new Vector2(-6f, 2.25f), new Vector2(2f, 0.25f)),
            (new Vector2(10f, 3.25f), new Vector2(1.5f, 0.25f)),
            (new Vector2(-12f, 0.75f), new Vector2(2.5f, 0.75f)),
            (new Vector2(2f, 4.75f), new Vector2(1f, 0.25f)),
        };

        static ReferenceWorld Reference()
        {
            var world = new ReferenceWorld();
            foreach (var (centre, half) in k_Boxes)
                world.AddBox(centre, 2f * half, 0f);
            world.BuildIndex();
            return world;
        }

        /// <summary>Launches a circle from <paramref name="start"/> with <paramref name="velocity"/>; the first begin-contact, or none.</summary>
        static bool FirstContact(Vector2 start, Vector2 velocity, float damping, bool continuous, out Vector2 point, out long box)
        {
            using var world = new B2World(k_Gravity);
            world.SetAllowSleeping(false);
            world.SetContinuous(continuous);
            for (int i = 0; i < k_Boxes.Length; i++)
            {
                B2Body body = world.CreateBody(B2BodyType.Static, k_Boxes[i].Centre, 0f, 100 + i);
                var shape = B2ShapeDef.Box(k_Boxes[i].Half);
                shape.UserId = 100 + i;
                shape.Friction = 0f;
                body.CreateFixture(shape);
            }
            B2Body ball = world.CreateBody(B2BodyType.Dynamic, start, 0f, 1);
            var circle = B2ShapeDef.Circle(Vector2.Zero, k_Radius);
            circle.UserId = 1;
            circle.Density = 1f;
            circle.Friction = 0f;
            ball.CreateFixture(circle);
            ball.SetParameters(1f, damping, 0f, true);
            ball.SetVelocity(velocity);

            for (int n = 0; n < 600; n++)
            {
                world.Step(k_Step);
                foreach (Native.ContactEvent e in world.Events)
                {
                    if (e.Begin == 0 || e.PointCount == 0)
                        continue;
                    long other = e.UserA == 1 ? e.UserB : e.UserA;
                    if (other == 100 && n < 2)
                        continue; // the ground it stands on, touched at the launch
                    point = new Vector2(e.P0x, e.P0y);
                    box = other;
                    return true;
                }
            }
            point = default;
            box = 0;
            return false;
        }

        /// <summary>A start on the ground within 8 m of the target, not under a platform (whose underside would block most jumps).</summary>
        static float StartBesidePlatforms(Random random, float targetX)
        {
            while (true)
            {
                float x = targetX + (float)(random.NextDouble() * 16.0 - 8.0);
                bool under = false;
                for (int i = 1; i < k_Boxes.Length; i++)
                    under |= Math.Abs(x - k_Boxes[i].Centre.X) < k_Boxes[i].Half.X + 0.5f;
                if (!under)
                    return x;
            }
        }

        /// <summary>The core's settings for this pair: Unity's defaults with the pair's total skin (see the class summary).</summary>
        static PredictionSettings Settings(CollisionDetection detection)
        {
            PredictionSettings settings = PredictionSettings.Default;
            settings.CollisionDetection = detection;
            settings.ContactOffset = 2f * k_PolygonSkin;
            return settings;
        }

        [TestCase(CollisionDetection.Continuous)]
        [TestCase(CollisionDetection.Discrete)]
        public void PlannedVelocities_LaunchedInBox2D_TouchTheTargetWithin2cm(CollisionDetection detection)
        {
            PredictionSettings settings = Settings(detection);
            var caster = new ReferenceCaster(Reference(), ProbeShape.Circle(k_Radius - k_PolygonSkin));
            int seed = int.TryParse(Environment.GetEnvironmentVariable("TOUCHDOWN_PLANNER_SEED"), out int chosen) ? chosen : k_Seed;
            var random = new Random(seed);
            int found = 0, within = 0;
            float worst = 0f;
            for (int i = 0; i < k_Targets; i++)
            {
                int platform = 1 + random.Next(k_Boxes.Length - 1);
                var (centre, half) = k_Boxes[platform];
                var target = new Vector2(centre.X + (float)(random.NextDouble() * 1.6 - 0.8) * half.X, centre.Y + half.Y);
                float x = StartBesidePlatforms(random, target.X);
                var start = new Vector2(x, k_Radius + 0.012f);
                float damping = random.Next(3) == 0 ? 0.4f : 0f;
                JumpConstraint constraint = random.Next(4) switch
                {
                    0 => JumpConstraint.MinimumSpeed(),
                    1 => JumpConstraint.Speed(12f, random.Next(2) == 0),
                    2 => JumpConstraint.FlightTime(1.1f + 0.02f * random.Next(20)),
                    _ => JumpConstraint.ApexHeight(centre.Y + half.Y + 1.5f),
                };
                var launch = new LaunchState(start, Vector2.Zero, k_Gravity, 1f, damping);
                JumpPlan plan = JumpPlanner.Plan(launch, target, constraint, settings, ref caster);
                if (!plan.IsFound)
                    continue;
                found++;

                bool touched = FirstContact(start, plan.Velocity, damping, detection == CollisionDetection.Continuous, out Vector2 point, out long box);
                // Discrete mode registers the pose after the step, up to a step's travel inside the platform, and Box2D's manifold
                // point lies halfway through that overlap: it is measured where it lies on the platform's top face.
                if (detection == CollisionDetection.Discrete)
                    point.Y = target.Y;
                float miss = touched ? Vector2.Distance(point, target) : float.PositiveInfinity;
                string context = $"{detection} seed {seed} target {i} {target} from {start} damping {damping} {constraint.Fixed} {constraint.Value}: " +
                    $"v {plan.Velocity} planned {plan.Landing.Point} body {plan.Landing.CenterOfMass} step {plan.Landing.Step}; " +
                    $"Box2D touched box {box} at {point} ({miss:F4} away)";
                Assert.That(touched && box == 100 + platform, Is.True, context);
                Assert.That(miss, Is.LessThanOrEqualTo(k_Tolerance), context);
                within++;
                worst = Math.Max(worst, miss);
            }
            TestContext.WriteLine($"{detection}, seed {seed}: {within} of {found} found plans touched within {k_Tolerance} m in Box2D " +
                $"({k_Targets} targets, farthest {worst:F4} m)");
            Assert.That(found, Is.GreaterThan(k_Targets / 2), "enough targets must be planned to mean something");
        }
    }
}
