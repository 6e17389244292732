using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests.Casting
{
    /// <summary>
    /// The padding of every primitive's box in the reference world's index (a little more than float rounding) against the
    /// sweeps it exists for. Far from the origin a box edge grown by the probe's reach is rounded to the coarse float grid
    /// there, up to half a grid step inside the true reach. A sweep that enters the true reach of a ground segment A just
    /// before that rounded edge, and touches a wall B in between, would see A's box entered after B's contact and cull A
    /// (a box entered after the best hit holds nothing earlier), reporting the later wall. Ground truth in double precision.
    /// </summary>
    public class BoxPaddingTests
    {
        const int k_Seed = 20261218;

        [Test]
        public void ContactJustInsideARoundedBoxEdge_IsNotCulledByALaterHit()
        {
            var random = new Random(k_Seed);
            int adversarial = 0;
            for (int q = 0; q < 4000; q++)
            {
                // Ground A at a height where the float grid is about 1e-3; the sweep runs from x = 0 to 1 (a fine grid)
                // while it falls 2, so its contact with A (skin S) lies at t_A = (1 − S)/2.
                float ground = (float)Math.Round(4000 + random.NextDouble() * 30000);
                float skin = (float)(0.005 + random.NextDouble() * 0.045);
                double rounded = (double)(ground + skin); // A's box top without padding: float(ground + skin)
                double shortfall = ((double)ground + skin) - rounded;
                if (!(shortfall > 4e-5))
                    continue; // the rounded edge must lie clearly inside the true reach
                adversarial++;

                var start = new Vector2(0f, ground + 1f);
                var end = new Vector2(1f, ground - 1f);
                double tA = (start.Y - ((double)ground + skin)) / (start.Y - (double)end.Y);
                double tBox = (start.Y - rounded) / (start.Y - (double)end.Y);
                // Wall B touched half-way between A's true contact and its rounded box edge.
                float wall = (float)(0.5 * (tA + tBox) + skin);
                var wallA = new Vector2(wall, ground - 3f);
                var wallB = new Vector2(wall, ground + 3f);
                var groundA = new Vector2(-50f, ground);
                var groundB = new Vector2(50f, ground);

                for (int order = 0; order < 2; order++)
                {
                    var world = new ReferenceWorld();
                    if (order == 0)
                    {
                        world.AddEdgeChain(new[] { wallA, wallB });
                        world.AddEdgeChain(new[] { groundA, groundB });
                    }
                    else
                    {
                        world.AddEdgeChain(new[] { groundA, groundB });
                        world.AddEdgeChain(new[] { wallA, wallB });
                    }
                    var caster = new ReferenceCaster(world, ProbeShape.Point);
                    Assert.That(caster.Cast(new SweepQuery(start, end, skin, false), out CastHit hit), Is.True);
                    Assert.That(hit.Fraction, Is.EqualTo(tA).Within(2e-5),
                        $"seed {k_Seed}, query {q}, order {order}: ground {ground}, skin {skin}: the ground's contact, not the wall's at {0.5 * (tA + tBox):F6}");
                }
            }
            Assert.That(adversarial, Is.GreaterThan(500), "enough grounds should round their box edge inside the reach");
        }
    }
}
