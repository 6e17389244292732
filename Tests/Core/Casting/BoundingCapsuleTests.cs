using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// Every node of the reference world's hierarchy keeps a bounding capsule; the queries take its entry as a bound for the
    /// whole subtree, so every primitive of the subtree must lie inside it: each vertex within the thickness, less the
    /// primitive's radius, of the axis. Checked in double over seeded worlds of chains, polygons, circles and boxes.
    /// </summary>
    public class BoundingCapsuleTests
    {
        const int k_Seed = 20261218;

        [Test]
        public void EveryNodesCapsule_HoldsItsSubtree()
        {
            var random = new Random(k_Seed);
            int nodesChecked = 0;
            for (int w = 0; w < 20; w++)
            {
                var world = new ReferenceWorld();
                double scale = Math.Pow(10, -1 + 5 * random.NextDouble());
                var chain = new Vector2[200 + random.Next(300)];
                double x = 0, y = 0;
                for (int i = 0; i < chain.Length; i++)
                {
                    x += scale * (0.001 + random.NextDouble() * 0.01);
                    y += scale * (random.NextDouble() - 0.5) * 0.01;
                    chain[i] = new Vector2((float)(x + 1e3 * w), (float)y);
                }
                world.AddEdgeChain(chain);
                for (int i = 0; i < 30; i++)
                {
                    var centre = new Vector2((float)(random.NextDouble() * x), (float)((random.NextDouble() - 0.5) * scale));
                    if (i % 3 == 0)
                        world.AddCircle(centre, (float)(scale * 0.01 * random.NextDouble() + 1e-3));
                    else
                        world.AddBox(centre, new Vector2((float)(scale * 0.02 * random.NextDouble() + 1e-3), (float)(scale * 0.01 + 1e-3)), (float)(random.NextDouble() * 180));
                }
                world.EnsureIndex();
                PrimitiveBvh index = world.Index;
                PrimitiveStore store = world.Store;
                for (int node = 0; node < index.Nodes; node++)
                {
                    Vector2 a = index.Capsule[node].AxisA, b = index.Capsule[node].AxisB;
                    double thickness = index.Node[node].Thickness;
                    Check(index, store, node, node, a, b, thickness, $"seed {k_Seed} world {w} node {node}");
                    nodesChecked++;
                }
            }
            Assert.That(nodesChecked, Is.GreaterThan(1000));
        }

        static void Check(PrimitiveBvh index, PrimitiveStore store, int root, int node, Vector2 a, Vector2 b, double thickness, string what)
        {
            int first = index.Node[node].First, count = index.Node[node].Count;
            if (count == 0)
            {
                Check(index, store, root, first, a, b, thickness, what);
                Check(index, store, root, first + 1, a, b, thickness, what);
                return;
            }
            for (int k = first; k < first + count; k++)
            {
                int p = index.Order[k];
                for (int v = store.First[p]; v < store.First[p] + store.VertexCount[p]; v++)
                {
                    double reach = Distance(store.Points[v], a, b) + store.Radius[p];
                    Assert.That(reach, Is.LessThanOrEqualTo(thickness), $"{what}: primitive {p} vertex {v}");
                }
            }
        }

        static double Distance(Vector2 p, Vector2 a, Vector2 b)
        {
            double ex = (double)b.X - a.X, ey = (double)b.Y - a.Y, px = (double)p.X - a.X, py = (double)p.Y - a.Y;
            double ee = ex * ex + ey * ey;
            double u = ee > 0 ? Math.Max(0, Math.Min(1, (px * ex + py * ey) / ee)) : 0;
            double dx = px - u * ex, dy = py - u * ey;
            return Math.Sqrt(dx * dx + dy * dy);
        }
    }
}
