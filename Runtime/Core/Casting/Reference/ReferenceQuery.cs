using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace Touchdown
{
    /// <summary>
    /// One sweep through a <see cref="ReferenceWorld"/>: walks the bounding-volume hierarchy nearest-first with the node boxes
    /// grown by the probe's half-extent (a slab test of the sweep segment, clipped to the best fraction so far) and sweeps each
    /// primitive it reaches with <see cref="ConvexSweep"/>. Everything lives on the stack: no allocation, safe to run concurrently.
    /// </summary>
    internal static class ReferenceQuery
    {
        // Primitives whose bounding circle is below this fraction of the probe's reach get the circle test of MayReach
        // before the narrow phase (dense terrain: centimetre segments under a metre-sized probe); larger ones gain nothing.
        internal const float k_SmallPrimitive = 0.5f;

        // Below this fraction of the reach, a conservative sweep takes the bounding disc's entry as the primitive's contact.
        const float k_TinyPrimitive = 0.05f;

        /// <summary>
        /// Sweeps <paramref name="probe"/> along <paramref name="query"/> through <paramref name="world"/> by the rules of
        /// <see cref="SweepQuery"/>; false for non-finite or out-of-range input, an empty world, or no qualifying contact.
        /// </summary>
        internal static bool Cast(ReferenceWorld world, in ProbeCore probe, in SweepQuery query, out CastHit hit)
        {
            hit = default;
            Vector2 start = query.Start;
            float inflation = query.Inflation;
            if (!IsWithin(start) || !IsWithin(query.End) || !(inflation - inflation == 0f) || inflation > ReferenceWorld.MaxCoordinate)
                return false;

            PrimitiveStore store = world.Store;
            world.EnsureIndex();
            if (store.Count == 0)
                return false;

            PrimitiveBvh index = world.Index;
            inflation = Math.Max(inflation, 0f);
            Vector2 d = query.End - start;
            float probeRadius = probe.Radius + inflation;
            Vector2 reach = probe.HalfExtent + new Vector2(inflation, inflation);

            Span<Vector2> core = stackalloc Vector2[ConvexSweep.k_MaxProbeVertices];
            Span<Vector2> target = stackalloc Vector2[ConvexSweep.k_MaxTargetVertices];
            Span<Vector2> scratch = stackalloc Vector2[ConvexSweep.k_MaxDifferenceVertices];
            Span<int> stack = stackalloc int[PrimitiveBvh.k_StackSize];
            Span<float> stackEntry = stackalloc float[PrimitiveBvh.k_StackSize];
            int coreCount = probe.CopyTo(core);
            Vector2 acrossCore = probe.Across;

            // The slab tests divide by the sweep's components once per cast, not once per box.
            var inv = new Vector2(Inverse(d.X), Inverse(d.Y));
            float reachMax = Math.Max(reach.X, reach.Y);
            bool conservative = query.Conservative;
            float bestT = 1f;
            int bestPrimitive = -1;
            Vector2 bestNormal = default, bestPoint = default;
            // A closed-form conservative best (bounding disc or capsule entry) keeps the segment its features come from; they
            // are computed once, for the final best, not for every improvement.
            bool bestFromBound = false;
            Vector2 boundA = default, boundB = default;
            bool bestInside = false;
            int top = 0;
            BvhNode[] nodes = index.Node;
            BvhCapsule[] capsules = index.Capsule;
            if (SlabEntry(nodes[0].Min - reach, nodes[0].Max + reach, start, inv, bestT, out float rootEntry))
            {
                stack[top] = 0;
                stackEntry[top++] = rootEntry;
            }

            while (top > 0)
            {
                top--;
                int node = stack[top];
                // A node entered after the best hit holds nothing earlier. A conservative sweep wants only the earliest fraction,
                // not which surface holds it, so it also drops nodes entered exactly at it, and stops at a hit at 0.
                if (stackEntry[top] > bestT || (conservative && bestPrimitive >= 0 && stackEntry[top] >= bestT))
                    continue;

                ref BvhNode current = ref nodes[node];
                if (conservative && coreCount <= 2 && current.Thickness < k_TinyPrimitive * reachMax)
                {
                    // A whole subtree thin beside the probe (a run of centimetre segments under a metre-sized probe, however
                    // long): as for a tiny primitive below, the entry of its bounding capsule stands for all of it, the probe
                    // grown by at most the capsule's diameter across, a superset the sweep contract allows.
                    ref BvhCapsule capsule = ref capsules[node];
                    if (CapsuleEntry(ref capsule, current.Thickness + probeRadius, start, core, coreCount, acrossCore, d, bestT, out float nodeT) &&
                        (bestPrimitive < 0 || nodeT < bestT))
                    {
                        bestT = nodeT;
                        bestPrimitive = capsule.AnyPrimitive;
                        bestFromBound = true;
                        boundA = capsule.AxisA - start;
                        boundB = capsule.AxisB - start;
                        bestInside = nodeT <= 0f;
                        if (bestT <= 0f)
                            break; // nothing can be reached before the start
                    }

                    continue;
                }

                int first = current.First;
                int count = current.Count;
                if (count == 0)
                {
                    // Push the farther child first so the nearer one is swept first and tightens bestT sooner.
                    bool hitL = ChildEntry(ref nodes[first], ref capsules[first], start, reach, inv, core, coreCount, acrossCore, probeRadius, d, bestT, conservative ? 0f : reachMax, out float tL);
                    bool hitR = ChildEntry(ref nodes[first + 1], ref capsules[first + 1], start, reach, inv, core, coreCount, acrossCore, probeRadius, d, bestT, conservative ? 0f : reachMax, out float tR);
                    if (hitL && hitR)
                    {
                        bool leftNearer = tL <= tR;
                        stack[top] = leftNearer ? first + 1 : first;
                        stackEntry[top++] = leftNearer ? tR : tL;
                        stack[top] = leftNearer ? first : first + 1;
                        stackEntry[top++] = leftNearer ? tL : tR;
                    }
                    else if (hitL || hitR)
                    {
                        stack[top] = hitL ? first : first + 1;
                        stackEntry[top++] = hitL ? tL : tR;
                    }

                    continue;
                }

                for (int k = first; k < first + count; k++)
                {
                    int p = index.Order[k];
                    Vector2 lo = store.Min[p] - reach, hi = store.Max[p] + reach;
                    if (!SlabEntry(lo, hi, start, inv, bestT, out float primitiveEntry) ||
                        (conservative && bestPrimitive >= 0 && primitiveEntry >= bestT))
                    {
                        continue; // the primitive's own box is out of reach (or, conservative, reached no earlier than the best hit)
                    }

                    float bound = store.BoundRadius[p];
                    bool small = coreCount <= 2 && bound < k_SmallPrimitive * reachMax;
                    int n = store.VertexCount[p];
                    int firstPoint = store.First[p];
                    if (small && !conservative && coreCount == 2 && n == 2)
                    {
                        // An exact sweep of a capsule core past a segment much smaller than the probe: the segment's own bound
                        // (tighter than its disc) says whether its narrow phase could reach it by the best hit.
                        Vector2 a = store.Points[firstPoint], b = store.Points[firstPoint + 1];
                        if (!CapsuleBound.ParallelogramEntry(a - start, b - start, UnitNormal(b - a), store.Radius[p] + probeRadius, core, acrossCore, d,
                                bestT, out _))
                        {
                            continue;
                        }
                    }
                    else if (small)
                    {
                        // A primitive much smaller than the probe: first its bounding disc, reached no later than the primitive.
                        Vector2 centre = store.BoundCenter[p] - start;
                        if (!CapsuleBound.DiscEntry(centre, bound + probeRadius, core, coreCount, d, bestT, out float discT) ||
                            (conservative && bestPrimitive >= 0 && discT >= bestT))
                        {
                            continue; // the disc is reached too late or never
                        }

                        if (conservative && bound < k_TinyPrimitive * reachMax)
                        {
                            // A conservative sweep may stand for the probe by any superset: here the probe grown by the disc's
                            // diameter at most, a small fraction of its size. The disc's entry is then the contact, no later than
                            // the primitive's own, so the narrow phase is skipped.
                            bestT = discT;
                            bestPrimitive = p;
                            bestFromBound = true;
                            boundA = centre;
                            boundB = centre;
                            bestInside = discT <= 0f;
                            continue;
                        }
                    }

                    if (n == 2)
                    {
                        if (!ClipSegment(store.Points[firstPoint], store.Points[firstPoint + 1], start, d, reach, target))
                            continue; // the segment itself passes outside the swept box
                    }
                    else
                    {
                        for (int i = 0; i < n; i++)
                            target[i] = store.Points[firstPoint + i] - start;
                    }

                    if (conservative && coreCount == 1 && (n == 2 ? store.Radius[p] == 0f : n == 1))
                    {
                        // A round probe against a segment or a circle: the obstacle in configuration space is a capsule (a disc),
                        // whose entry gives a conservative sweep its fraction in closed form, without the general narrow phase.
                        Vector2 b = n == 2 ? target[1] : target[0];
                        if (CapsuleBound.Entry(target[0], b, store.Radius[p] + probeRadius, d, bestT, out float entryT) &&
                            (bestPrimitive < 0 || entryT < bestT))
                        {
                            bestT = entryT;
                            bestPrimitive = p;
                            bestFromBound = true;
                            boundA = target[0];
                            boundB = b;
                            bestInside = entryT <= 0f;
                        }

                        continue;
                    }

                    bool oneSided = store.OneSided[p];
                    Vector2 front = oneSided ? new Vector2(target[0].Y - target[1].Y, target[1].X - target[0].X) : default;
                    bool mayTouchAtStart = start.X >= lo.X && start.X <= hi.X && start.Y >= lo.Y && start.Y <= hi.Y;
                    var input = new ConvexSweepInput(d, bestT, conservative, oneSided, front, mayTouchAtStart);
                    if (ConvexSweep.Sweep(new RoundedConvex(target, n, store.Radius[p]), new RoundedConvex(core, coreCount, probeRadius), input,
                            scratch, out ConvexSweepOutput sweep) &&
                        (bestPrimitive < 0 || sweep.Fraction < bestT || (sweep.Fraction == bestT && p < bestPrimitive)))
                    {
                        bestT = sweep.Fraction;
                        bestPrimitive = p;
                        bestNormal = sweep.Normal;
                        bestPoint = sweep.Point;
                        bestFromBound = false;
                        bestInside = sweep.StartedInside;
                    }
                }

                if (conservative && bestPrimitive >= 0 && bestT <= 0f)
                    break; // nothing can be reached before the start
            }

            if (bestPrimitive < 0)
                return !conservative && query.ImpactTolerance > 0f && ReferenceImpact.Cast(world, probe, query, 1f, -1, out hit);

            Vector2 centroid = start + bestT * d;
            if (bestFromBound)
                CapsuleBound.Features(boundA, boundB, core, coreCount, bestT, d, out bestPoint, out bestNormal);
            Vector2 contact = start + bestPoint;
            if (!IsFinite(centroid) || !IsFinite(contact) || !IsFinite(bestNormal))
                return false;

            hit = new CastHit(contact, bestNormal, centroid, bestT, store.SurfaceId[bestPrimitive], bestInside);
            // A time-of-impact question: the engine stops at the earliest stop of all its contacts, which can be a pass by a
            // vertex of another primitive before this contact.
            if (!conservative && !bestInside && query.ImpactTolerance > 0f && ReferenceImpact.Cast(world, probe, query, bestT, bestPrimitive, out CastHit stop))
                hit = stop;
            return true;
        }

        /// <summary>
        /// When the sweep first reaches <paramref name="node"/>'s subtree, for pruning and ordering: its box grown by the probe's
        /// reach (a slab test), and for a subtree much smaller than a probe with a 1- or 2-point core also its bounding capsule
        /// (<see cref="CapsuleBound.SegmentEntry"/>), which is reached no earlier than anything inside and much later than the box
        /// beside a round probe end: under a metre-sized probe, runs of centimetre segments are then swept in the order the
        /// probe really meets them, so the first narrow phases find the contact and the rest are pruned.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static bool ChildEntry(ref BvhNode node, ref BvhCapsule capsule, Vector2 start, Vector2 reach, Vector2 inv, Span<Vector2> core, int coreCount,
            Vector2 acrossCore, float probeRadius, Vector2 d, float bestT, float reachMax, out float entry)
        {
            if (!SlabEntry(node.Min - reach, node.Max + reach, start, inv, bestT, out entry))
                return false;
            if (coreCount > 2 || !(node.Radius < k_SmallPrimitive * reachMax))
                return true;
            if (!CapsuleEntry(ref capsule, node.Thickness + probeRadius, start, core, coreCount, acrossCore, d, bestT, out float bound))
                return false;
            entry = Math.Max(entry, bound);
            return true;
        }

        /// <summary>
        /// When the probe core first comes within <paramref name="radius"/> of a subtree's bounding-capsule axis: by
        /// <see cref="CapsuleBound.ParallelogramEntry"/> for a 2-point core, by <see cref="CapsuleBound.SegmentEntry"/> otherwise.
        /// </summary>
        static bool CapsuleEntry(ref BvhCapsule capsule, float radius, Vector2 start, Span<Vector2> core, int coreCount, Vector2 acrossCore, Vector2 d,
            float maxT, out float t)
        {
            Vector2 a = capsule.AxisA - start, b = capsule.AxisB - start;
            return coreCount == 2
                ? CapsuleBound.ParallelogramEntry(a, b, capsule.Across, radius, core, acrossCore, d, maxT, out t)
                : CapsuleBound.SegmentEntry(a, b, radius, core, coreCount, d, maxT, out t);
        }

        /// <summary>
        /// The part of segment a→b inside the sweep's box (grown by the reach and a margin), relative to the sweep start,
        /// computed in double. A long edge (ground 2000 units wide) has its far ends ~1000 units from the start, where float
        /// relative coordinates are off by ~1e-4 across the edge, enough to miss a crossing; the clipped ends lie within the
        /// box, so their relative coordinates are small and precise. The cut ends lie a margin beyond the reach of the probe,
        /// so no contact with the artificial ends can occur and nothing reachable is removed (conservative sweeps stay supersets).
        /// </summary>
        /// <returns>False when the segment misses the box.</returns>
        internal static bool ClipSegment(Vector2 a, Vector2 b, Vector2 start, Vector2 d, Vector2 reach, Span<Vector2> target)
        {
            double margin = 0.01 + 0.01 * Math.Max(reach.X, reach.Y);
            double minX = Math.Min(0.0, d.X) - reach.X - margin, maxX = Math.Max(0.0, d.X) + reach.X + margin;
            double minY = Math.Min(0.0, d.Y) - reach.Y - margin, maxY = Math.Max(0.0, d.Y) + reach.Y + margin;
            double ax = (double)a.X - start.X, ay = (double)a.Y - start.Y;
            double ux = (double)b.X - a.X, uy = (double)b.Y - a.Y;
            double t0 = 0.0, t1 = 1.0;
            if (!ClipAxis(ax, ux, minX, maxX, ref t0, ref t1) || !ClipAxis(ay, uy, minY, maxY, ref t0, ref t1))
                return false;

            target[0] = new Vector2((float)(ax + t0 * ux), (float)(ay + t0 * uy));
            target[1] = new Vector2((float)(ax + t1 * ux), (float)(ay + t1 * uy));
            return true;
        }

        // Liang–Barsky on one axis: narrows [t0, t1] to where p + t·u lies in [min, max].
        static bool ClipAxis(double p, double u, double min, double max, ref double t0, ref double t1)
        {
            if (u == 0.0)
                return p >= min && p <= max;

            double ta = (min - p) / u, tb = (max - p) / u;
            if (ta > tb)
            {
                double swap = ta;
                ta = tb;
                tb = swap;
            }

            t0 = Math.Max(t0, ta);
            t1 = Math.Min(t1, tb);
            return t0 <= t1;
        }

        // Once per cast, so inline here rather than through FiniteMath: |x| ≤ limit is false for NaN and ±∞, and x − x is 0
        // exactly for finite x, NaN otherwise.
        static bool IsWithin(Vector2 v) => Math.Abs(v.X) <= ReferenceWorld.MaxCoordinate && Math.Abs(v.Y) <= ReferenceWorld.MaxCoordinate;

        // A unit normal of v for the slab bounds ((1, 0) for a zero vector: any direction keeps them valid).
        internal static Vector2 UnitNormal(Vector2 v)
        {
            float length = v.Length();
            return length > 0f ? new Vector2(-v.Y, v.X) / length : new Vector2(1f, 0f);
        }

        static bool IsFinite(Vector2 v) => v.X - v.X == 0f && v.Y - v.Y == 0f;

        // 1/component, or 0 for a component too small to divide by (the segment then keeps that coordinate).
        internal static float Inverse(float component) => Math.Abs(component) < 1e-20f ? 0f : 1f / component;

        /// <summary>
        /// Slab test of the segment start + t·d, t in [0, maxT], against the box, with inv = 1/d per component computed once per
        /// cast (0 for a component too small to divide by, which is treated as zero: the segment never leaves that slab's
        /// coordinate): true when they meet, with the entry t.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static bool SlabEntry(Vector2 min, Vector2 max, Vector2 start, Vector2 inv, float maxT, out float entry)
        {
            float t0 = 0f, t1 = maxT;
            entry = 0f;
            if (inv.X == 0f)
            {
                if (start.X < min.X || start.X > max.X)
                    return false;
            }
            else
            {
                float ta = (min.X - start.X) * inv.X, tb = (max.X - start.X) * inv.X;
                t0 = Math.Max(t0, Math.Min(ta, tb));
                t1 = Math.Min(t1, Math.Max(ta, tb));
            }

            if (inv.Y == 0f)
            {
                if (start.Y < min.Y || start.Y > max.Y)
                    return false;
            }
            else
            {
                float ta = (min.Y - start.Y) * inv.Y, tb = (max.Y - start.Y) * inv.Y;
                t0 = Math.Max(t0, Math.Min(ta, tb));
                t1 = Math.Min(t1, Math.Max(ta, tb));
            }

            entry = t0;
            return t0 <= t1;
        }
    }
}
