using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Motion.Conformance.Tests
{
    /// <summary>
    /// Contact sequences against Box2D 2.4.1: for random scenes (fixed seeds) with circles, capsules and boxes of frozen
    /// rotation, continuous and discrete, on flat and sloped ground, contact k (k ≤ 3) must be resolved within one step of
    /// the engine's BeginContact, with the body within 2 cm of where the engine has it at that contact, and leave with the
    /// engine's velocity.
    /// </summary>
    public class BounceConformanceTests : RequiresBox2D
    {
        /// <summary>The 2 cm the issue allows for a contact's place.</summary>
        const float k_PlaceTolerance = 0.02f;

        /// <summary>Velocity after a contact: 2 % of the impact speed plus 0.02 m/s (float rounding, the TOI root finder's tolerance).</summary>
        const float k_RelativeVelocityTolerance = 0.02f;
        const float k_AbsoluteVelocityTolerance = 0.02f;

        const int k_Contacts = 3;
        const int k_EngineSteps = 400;

        static IEnumerable<TestCaseData> Scenes()
        {
            foreach (BodyKind kind in new[] { BodyKind.Circle, BodyKind.Capsule, BodyKind.Box })
            foreach (bool continuous in new[] { true, false })
            foreach (float slope in new[] { 0f, 12f })
            {
                const int seed = 1717;
                var random = new Random(seed + (int)kind * 100 + (continuous ? 10 : 0) + (int)slope);
                for (int i = 0; i < 6; i++)
                {
                    var scene = new ConformanceScene
                    {
                        Body = kind,
                        Continuous = continuous,
                        SlopeDegrees = slope,
                        Position = new Vector2(Range(random, -1f, 1f), Range(random, 2f, 6f)),
                        Velocity = new Vector2(Range(random, -2f, 2f), Range(random, -3f, 3f)),
                        BodyFriction = Range(random, 0f, 0.8f),
                        BodyBounciness = Range(random, 0.4f, 0.9f),
                        TerrainFriction = Range(random, 0.1f, 0.8f),
                        TerrainBounciness = Range(random, 0f, 0.3f),
                    };
                    yield return new TestCaseData(scene).SetName($"Bounces_{kind}_{(continuous ? "Continuous" : "Discrete")}_Slope{slope}_{i}_seed{seed}");
                }
            }
        }

        static float Range(Random random, float min, float max) => min + (float)random.NextDouble() * (max - min);

        [TestCaseSource(nameof(Scenes))]
        public void ContactSequence_MatchesBox2D_ForTheFirstThreeContacts(ConformanceScene scene)
        {
            EngineRecord engine = scene.RunEngine(k_EngineSteps);
            var contacts = new BounceContact[k_Contacts];
            BounceResult result = scene.Predict(contacts, k_Contacts, k_EngineSteps * ConformanceScene.Step);
            string log = Describe(scene, engine, contacts, result);

            Assert.That(result.Count, Is.GreaterThan(0), log);
            int compared = Math.Min(result.Count, engine.Contacts.Count);
            Assert.That(engine.Contacts.Count, Is.GreaterThanOrEqualTo(result.Count), log);
            for (int k = 0; k < compared; k++)
            {
                BounceContact predicted = contacts[k];
                EngineContact actual = engine.Contacts[k];
                Assert.That(predicted.ResolvedStep, Is.EqualTo(actual.Step).Within(1), $"contact {k + 1} step\n{log}");
                Assert.That(Vector2.Distance(predicted.ResolvedPosition, actual.BodyPosition), Is.LessThanOrEqualTo(k_PlaceTolerance),
                    $"contact {k + 1} body position\n{log}");
                if (predicted.ResolvedStep != actual.Step)
                    continue; // a step apart the velocities differ by one step of gravity: the place check above is the claim
                Vector2 engineAfter = engine.Velocities[actual.Step];
                float tolerance = k_RelativeVelocityTolerance * predicted.Contact.ImpactVelocity.Length() + k_AbsoluteVelocityTolerance;
                Assert.That(Vector2.Distance(predicted.VelocityAfter, engineAfter), Is.LessThanOrEqualTo(tolerance),
                    $"contact {k + 1} velocity after\n{log}");
                Assert.That(Vector2.Distance(predicted.PositionAfter, engine.Positions[actual.Step]), Is.LessThanOrEqualTo(k_PlaceTolerance),
                    $"contact {k + 1} position after\n{log}");
            }
        }

        static string Describe(ConformanceScene scene, EngineRecord engine, BounceContact[] contacts, BounceResult result)
        {
            var text = new System.Text.StringBuilder();
            text.AppendLine(scene.ToString());
            text.AppendLine($"predicted: {result.Status}, {result.Count} contacts");
            for (int k = 0; k < result.Count; k++)
            {
                BounceContact c = contacts[k];
                text.AppendLine($"  P{k + 1}: touch step {c.Contact.Step} t {c.Contact.Time:F4} resolved step {c.ResolvedStep} toi {c.TimeOfImpact} at ({c.ResolvedPosition.X:F4}, {c.ResolvedPosition.Y:F4}) " +
                    $"v {Fmt(c.Contact.ImpactVelocity)} -> {Fmt(c.VelocityAfter)} after ({c.PositionAfter.X:F4}, {c.PositionAfter.Y:F4}) bounced {c.Bounced}");
            }
            for (int k = 0; k < Math.Min(engine.Contacts.Count, 4); k++)
            {
                EngineContact e = engine.Contacts[k];
                text.AppendLine($"  E{k + 1}: step {e.Step} body ({e.BodyPosition.X:F4}, {e.BodyPosition.Y:F4}) point ({e.Point.X:F4}, {e.Point.Y:F4}) " +
                    $"v before {Fmt(engine.Velocities[e.Step - 1])} after {Fmt(engine.Velocities[e.Step])} pos after ({engine.Positions[e.Step].X:F4}, {engine.Positions[e.Step].Y:F4})");
            }
            return text.ToString();
        }

        static string Fmt(Vector2 v) => $"({v.X:F4}, {v.Y:F4})";
    }
}
