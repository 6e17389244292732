using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Motion.Conformance.Tests
{
    /// <summary>
    /// Landings and bounces on terrain moving at constant velocity against Box2D kinematic bodies with the same velocity:
    /// contact k (k ≤ 3) agrees as on static ground (<see cref="SequenceCheck"/>). Fixed seeds.
    /// </summary>
    public class MovingConformanceTests : RequiresBox2D
    {
        const int k_Contacts = 3;
        const int k_EngineSteps = 400;

        static readonly Vector2[] s_Velocities =
        {
            new Vector2(0f, 1.5f), new Vector2(0f, -0.8f), new Vector2(2f, 0f), new Vector2(-1.5f, 0.5f),
        };

        static IEnumerable<TestCaseData> Scenes()
        {
            const int seed = 1718;
            foreach (BodyKind kind in new[] { BodyKind.Circle, BodyKind.Capsule, BodyKind.Box })
                foreach (bool continuous in new[] { true, false })
                    for (int v = 0; v < s_Velocities.Length; v++)
                    {
                        var random = new Random(seed + (int)kind * 100 + (continuous ? 10 : 0) + v);
                        for (int i = 0; i < 2; i++)
                        {
                            var scene = new ConformanceScene
                            {
                                Body = kind,
                                Continuous = continuous,
                                TerrainVelocity = s_Velocities[v],
                                Position = new Vector2(Range(random, -1f, 1f), Range(random, 2f, 6f)),
                                Velocity = new Vector2(Range(random, -2f, 2f), Range(random, -3f, 3f)),
                                BodyFriction = Range(random, 0f, 0.8f),
                                BodyBounciness = Range(random, 0.4f, 0.9f),
                                TerrainFriction = Range(random, 0.1f, 0.8f),
                                TerrainBounciness = Range(random, 0f, 0.3f),
                            };
                            yield return new TestCaseData(scene).SetName(
                                $"Moving_{kind}_{(continuous ? "Continuous" : "Discrete")}_V{s_Velocities[v].X}_{s_Velocities[v].Y}_{i}_seed{seed}");
                        }
                    }
        }

        static float Range(Random random, float min, float max) => min + (float)random.NextDouble() * (max - min);

        static IEnumerable<TestCaseData> TurningScenes()
        {
            const int seed = 1719;
            foreach (bool continuous in new[] { true, false })
                foreach (float turn in new[] { 10f, -15f })
                {
                    var random = new Random(seed + (continuous ? 10 : 0) + (int)turn);
                    for (int i = 0; i < 3; i++)
                    {
                        var scene = new ConformanceScene
                        {
                            Body = BodyKind.Circle,
                            Continuous = continuous,
                            TerrainAngularVelocity = turn,
                            TerrainHalfSize = new Vector2(3f, 0.25f),
                            Position = new Vector2(Range(random, -0.8f, 0.8f), Range(random, 2f, 5f)),
                            Velocity = new Vector2(Range(random, -0.5f, 0.5f), Range(random, -2f, 2f)),
                            BodyFriction = Range(random, 0f, 0.8f),
                            BodyBounciness = Range(random, 0.3f, 0.6f),
                            TerrainFriction = Range(random, 0.1f, 0.8f),
                        };
                        yield return new TestCaseData(scene).SetName(
                            $"Turning_Circle_{(continuous ? "Continuous" : "Discrete")}_W{turn}_{i}_seed{seed}");
                    }
                }
        }

        /// <summary>
        /// A plank turning about its centre (Box2D kinematic angular velocity), circles only: the landing (contact 1) agrees as on
        /// static ground. Later contacts are not claimed: bounces off a turning surface are a documented approximation.
        /// </summary>
        [TestCaseSource(nameof(TurningScenes))]
        public void Landing_OnATurningKinematicPlank_MatchesBox2D(ConformanceScene scene) =>
            SequenceCheck.AssertMatchesEngine(scene, 1, k_EngineSteps);

        [TestCaseSource(nameof(Scenes))]
        public void ContactSequence_OnAKinematicPlatform_MatchesBox2D(ConformanceScene scene) =>
            SequenceCheck.AssertMatchesEngine(scene, k_Contacts, k_EngineSteps);
    }
}
