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
        public void ContactSequence_MatchesBox2D_ForTheFirstThreeContacts(ConformanceScene scene) =>
            SequenceCheck.AssertMatchesEngine(scene, k_Contacts, k_EngineSteps);
    }
}
