using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Bounding-volume hierarchy over the primitives of a <see cref="PrimitiveStore"/>: top-down, split at the median of the
    /// longest centroid axis, at most <see cref="k_LeafSize"/> primitives per leaf. Median splits keep it balanced, so its depth is
    /// at most log2(count) + 1 ≤ 32 and a traversal stack of <see cref="k_StackSize"/> entries never overflows.
    /// Arrays are reserved while shapes are added, so <see cref="Build"/> (run by the first cast) allocates nothing.
    /// </summary>
    internal sealed class PrimitiveBvh
    {
        internal const int k_LeafSize = 4;
        internal const int k_StackSize = 64;

        // Node i: bounds; a leaf (Count > 0) holds Order[First .. First + Count); an inner node has children First and First + 1.
        // Each node's fields lie together (one or two cache lines per sibling pair), as a query reads them together.
        internal BvhNode[] Node = Array.Empty<BvhNode>();
        internal BvhCapsule[] Capsule = Array.Empty<BvhCapsule>();
        internal int[] Order = Array.Empty<int>();

        internal int Nodes;

        /// <summary>Grows the arrays so a tree over <paramref name="primitiveCount"/> primitives fits.</summary>
        internal void Reserve(int primitiveCount)
        {
            if (Order.Length >= primitiveCount)
                return;

            int capacity = Math.Max(primitiveCount, 2 * Order.Length);
            Order = new int[capacity];
            Node = new BvhNode[2 * capacity];
            Capsule = new BvhCapsule[2 * capacity];
        }

        /// <summary>Rebuilds the tree over every primitive of <paramref name="store"/> (after <see cref="Reserve"/>).</summary>
        internal void Build(PrimitiveStore store)
        {
            int count = store.Count;
            for (int i = 0; i < count; i++)
                Order[i] = i;

            Nodes = 1;
            if (count > 0)
                BuildNode(store, 0, 0, count);
        }

        void BuildNode(PrimitiveStore store, int node, int lo, int hi)
        {
            Vector2 min = new Vector2(float.PositiveInfinity), max = new Vector2(float.NegativeInfinity);
            Vector2 cmin = min, cmax = max;
            for (int i = lo; i < hi; i++)
            {
                int p = Order[i];
                min = Vector2.Min(min, store.Min[p]);
                max = Vector2.Max(max, store.Max[p]);
                Vector2 c = store.Min[p] + store.Max[p];
                cmin = Vector2.Min(cmin, c);
                cmax = Vector2.Max(cmax, c);
            }

            ref BvhNode n = ref Node[node];
            n.Min = min;
            n.Max = max;
            // Half the diagonal, widened by more than the float rounding of the centre and of the length itself.
            float size = Math.Max(Math.Max(Math.Abs(min.X), Math.Abs(min.Y)), Math.Max(Math.Abs(max.X), Math.Abs(max.Y)));
            n.Radius = 0.5f * Vector2.Distance(min, max) * (1f + 1e-6f) + 1e-6f * size;
            BoundingCapsule(store, node, lo, hi, max.X - min.X >= max.Y - min.Y, size);
            if (hi - lo <= k_LeafSize)
            {
                n.First = lo;
                n.Count = hi - lo;
                Capsule[node].AnyPrimitive = Order[lo];
                int surface = store.SurfaceId[Order[lo]];
                for (int i = lo + 1; i < hi && surface != 0; i++)
                    surface = store.SurfaceId[Order[i]] == surface ? surface : 0;
                Capsule[node].SingleSurface = surface;
                return;
            }

            int axis = cmax.X - cmin.X >= cmax.Y - cmin.Y ? 0 : 1;
            int mid = (lo + hi) >> 1;
            Select(store, lo, hi - 1, mid, axis);
            int left = Nodes;
            Nodes += 2;
            n.First = left;
            n.Count = 0;
            BuildNode(store, left, lo, mid);
            BuildNode(store, left + 1, mid, hi);
            Capsule[node].AnyPrimitive = Capsule[left].AnyPrimitive;
            int single = Capsule[left].SingleSurface;
            Capsule[node].SingleSurface = single == Capsule[left + 1].SingleSurface ? single : 0;
        }

        /// <summary>
        /// The bounding capsule of primitives Order[lo..hi): its axis joins the vertices with the smallest and the largest
        /// coordinate along the box's longer side, its thickness is the largest distance of any vertex from that axis plus the
        /// vertex's primitive radius. A primitive is its vertices' convex hull grown by its radius, and a capsule is convex, so
        /// the whole subtree lies inside. The thickness is widened by more than the float rounding of the distances (computed
        /// in double) and of the coordinates, like the boxes' pad.
        /// </summary>
        void BoundingCapsule(PrimitiveStore store, int node, int lo, int hi, bool alongX, float size)
        {
            Vector2 a = default, b = default;
            float low = float.PositiveInfinity, high = float.NegativeInfinity;
            for (int i = lo; i < hi; i++)
            {
                int p = Order[i];
                for (int k = store.First[p], end = store.First[p] + store.VertexCount[p]; k < end; k++)
                {
                    Vector2 v = store.Points[k];
                    float key = alongX ? v.X : v.Y;
                    if (key < low)
                    {
                        low = key;
                        a = v;
                    }
                    if (key > high)
                    {
                        high = key;
                        b = v;
                    }
                }
            }

            double ex = (double)b.X - a.X, ey = (double)b.Y - a.Y, ee = ex * ex + ey * ey;
            double thickness = 0.0;
            for (int i = lo; i < hi; i++)
            {
                int p = Order[i];
                for (int k = store.First[p], end = store.First[p] + store.VertexCount[p]; k < end; k++)
                {
                    Vector2 v = store.Points[k];
                    double vx = (double)v.X - a.X, vy = (double)v.Y - a.Y;
                    double u = ee > 0.0 ? Math.Max(0.0, Math.Min(1.0, (vx * ex + vy * ey) / ee)) : 0.0;
                    double dx = vx - u * ex, dy = vy - u * ey;
                    thickness = Math.Max(thickness, Math.Sqrt(dx * dx + dy * dy) + store.Radius[p]);
                }
            }

            ref BvhCapsule n = ref Capsule[node];
            n.AxisA = a;
            n.AxisB = b;
            Node[node].Thickness = (float)(thickness * (1.0 + 1e-6) + 1e-5 + 2e-6 * size);
            double length = Math.Sqrt(ee);
            n.Across = length > 0.0 ? new Vector2((float)(-ey / length), (float)(ex / length)) : new Vector2(0f, 1f);
        }

        // Quickselect (Hoare partition): afterwards Order[k] holds the k-th smallest centroid key and everything left of it is
        // no larger, everything right no smaller. Many equal keys still split evenly. The pivot is the median of three keys at
        // pseudo-random positions (a fixed-seed xorshift, so builds are deterministic): a median of the first, middle and last
        // keys is quadratic on ordered input with one outlier, e.g. a long edge chain followed by another shape.
        void Select(PrimitiveStore store, int l, int r, int k, int axis)
        {
            uint state = 2463534242u ^ (uint)(l * 7919 + r);
            while (r > l)
            {
                uint span = (uint)(r - l + 1);
                float a = Key(store, Order[l + (int)(Next(ref state) % span)], axis);
                float b = Key(store, Order[l + (int)(Next(ref state) % span)], axis);
                float c = Key(store, Order[l + (int)(Next(ref state) % span)], axis);
                float pivot = Math.Max(Math.Min(a, b), Math.Min(Math.Max(a, b), c));
                int i = l, j = r;
                while (i <= j)
                {
                    while (Key(store, Order[i], axis) < pivot)
                        i++;

                    while (Key(store, Order[j], axis) > pivot)
                        j--;

                    if (i <= j)
                    {
                        int t = Order[i];
                        Order[i] = Order[j];
                        Order[j] = t;
                        i++;
                        j--;
                    }
                }

                if (k <= j)
                    r = j;
                else if (k >= i)
                    l = i;
                else
                    return;
            }
        }

        static uint Next(ref uint state)
        {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            return state;
        }

        static float Key(PrimitiveStore store, int p, int axis) =>
            axis == 0 ? store.Min[p].X + store.Max[p].X : store.Min[p].Y + store.Max[p].Y;
    }
}
