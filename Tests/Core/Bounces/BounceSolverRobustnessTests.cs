using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// Random scenes and inputs, bad values included (fixed seed; the seed is in the message): a contact sequence never throws,
    /// never writes past its buffer or its contact limit, reports a defined status, and its contacts run forward in time with
    /// finite velocities. On terrain that moves too.
    /// </summary>
    public class BounceSolverRobustnessTests
    {
        const int k_Seed = 1721;
        const int k_Cases = 300;

        static float Pick(Random random, float min, float max)
        {
            switch (random.Next(40))
            {
                case 0: return float.NaN;
                case 1: return float.PositiveInfinity;
                case 2: return -1f;
                default: return min + (float)random.NextDouble() * (max - min);
            }
        }

        static ReferenceWorld Terrain(Random random)
        {
            var world = new ReferenceWorld();
            world.AddBox(new Vector2(0f, -5f), new Vector2(60f, 10f), (float)(random.NextDouble() * 30.0 - 15.0));
            world.AddCircle(new Vector2((float)(random.NextDouble() * 10.0 - 5.0), 1f), 0.5f);
            world.AddEdgeChain(new[] { new Vector2(-30f, 8f), new Vector2(30f, 8f) });
            return world;
        }

        [Test]
        public void RandomInputs_NeverThrowAndKeepTheirBounds()
        {
            var random = new Random(k_Seed);
            var contacts = new BounceContact[6];
            for (int i = 0; i < k_Cases; i++)
            {
                ReferenceWorld world = Terrain(random);
                var probe = random.Next(3) == 0 ? ProbeShape.Box(new Vector2(0.4f, 0.6f)) : ProbeShape.Circle(0.3f);
                var settings = PredictionSettings.Default;
                settings.Model = (MotionModel)random.Next(3);
                settings.CollisionDetection = (CollisionDetection)random.Next(2);
                settings.MaxTime = Pick(random, 0.5f, 8f);
                var bounce = BounceSettings.Default;
                bounce.MaxContacts = random.Next(0, 9);
                bounce.BounceThreshold = Pick(random, 0f, 2f);
                bounce.BodyMaterial = new SurfaceMaterial(Pick(random, 0f, 1f), Pick(random, 0f, 1.2f));
                var materials = SurfaceMaterialTable.Uniform(new SurfaceMaterial(Pick(random, 0f, 1f), Pick(random, 0f, 1f)));
                var launch = new LaunchState(new Vector2(Pick(random, -5f, 5f), Pick(random, 0.5f, 7f)),
                    new Vector2(Pick(random, -8f, 8f), Pick(random, -8f, 8f)), new Vector2(0f, -9.81f));
                int buffer = random.Next(0, contacts.Length + 1);
                string context = $"case {i} (seed {k_Seed})";

                BounceResult result;
                if (random.Next(2) == 0)
                {
                    var caster = new ReferenceCaster(world, probe);
                    result = BounceSolver.Predict(launch, settings, bounce, ref caster, ref materials, contacts.AsSpan(0, buffer));
                }
                else
                {
                    var mover = new TerrainMover(Terrain(random), new Vector2(Pick(random, -3f, 3f), Pick(random, -3f, 3f)),
                        probe.Kind == CastShape.Circle ? (float)(random.NextDouble() * 60.0 - 30.0) : 0f, Vector2.Zero, 100);
                    if (!mover.IsValid)
                        mover = new TerrainMover(mover.World, Vector2.One);
                    var caster = new MovingTerrainCaster<ReferenceCaster>(new ReferenceCaster(world, probe), probe, new[] { mover });
                    var motion = caster;
                    result = BounceSolver.Predict(launch, settings, bounce, ref caster, ref materials, ref motion, contacts.AsSpan(0, buffer));
                }

                Assert.That(Enum.IsDefined(typeof(BounceStatus), result.Status) && result.Status != BounceStatus.None, Is.True, context);
                Assert.That(result.Count, Is.InRange(0, Math.Min(buffer, Math.Max(bounce.MaxContacts, 0))), context);
                Assert.That(result.Truncated, Is.EqualTo(result.Status == BounceStatus.BufferFull), context);
                float last = -1f;
                for (int k = 0; k < result.Count; k++)
                {
                    Assert.That(contacts[k].Contact.Time, Is.GreaterThanOrEqualTo(last), $"{context}, contact {k + 1} time");
                    last = contacts[k].Contact.Time;
                    Assert.That(FiniteMath.IsFinite(contacts[k].VelocityAfter) && FiniteMath.IsFinite(contacts[k].PositionAfter), Is.True, context);
                }
            }
        }
    }
}
