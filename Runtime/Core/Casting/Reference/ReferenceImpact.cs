using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// The rest of a time-of-impact question (<see cref="SweepQuery.ImpactTolerance"/>) to a <see cref="ReferenceWorld"/>:
    /// Box2D's time-of-impact solver (<see cref="EngineTimeOfImpact"/>) run for every primitive the probe comes within the
    /// target plus the tolerance of, with the gap measured as the exact sweep measures contact (the distance from the probe
    /// centre to the primitive's core grown by the probe's core, less both radii). The engine's TOI phase takes the earliest
    /// stop of all contacts, so the earliest stop strictly inside the sweep (on the front of a one-sided chain) is the
    /// answer: where the exact sweep missed, and also where it met a primitive but the solver stops the probe on another
    /// shape first (a pass by a vertex before a plain contact later in the step). No allocation: everything lives on the stack.
    /// </summary>
    internal static class ReferenceImpact
    {
        /// <summary>The largest time-of-impact tolerance answered (world units); larger or non-finite ones ask an ordinary sweep.</summary>
        internal const float k_MaxTolerance = 0.1f;

        /// <summary>
        /// Answers the time-of-impact question <paramref name="query"/> with the earliest solver stop before
        /// <paramref name="maxT"/>, reported as it is (<see cref="CastHit.TimeOfImpactStop"/>). Where the exact sweep met
        /// primitive <paramref name="plainPrimitive"/> at <paramref name="maxT"/>, that primitive's own stop competes too: when
        /// it is the earliest, the answer is false and the exact sweep's contact stands (the caller backs off from it as usual).
        /// </summary>
        /// <param name="world">The world.</param>
        /// <param name="probe">The probe's core.</param>
        /// <param name="query">The time-of-impact question.</param>
        /// <param name="maxT">The exact sweep's contact fraction, or 1 where it missed: only earlier stops count.</param>
        /// <param name="plainPrimitive">The primitive of that contact, or −1.</param>
        /// <param name="hit">The stop.</param>
        /// <returns>True when a stop on a primitive other than <paramref name="plainPrimitive"/> is the earliest.</returns>
        internal static bool Cast(ReferenceWorld world, in ProbeCore probe, in SweepQuery query, float maxT, int plainPrimitive, out CastHit hit)
        {
            hit = default;
            float tolerance = query.ImpactTolerance;
            float target = Math.Max(query.Inflation, 0f) + tolerance;
            PrimitiveStore store = world.Store;
            PrimitiveBvh index = world.Index;
            Vector2 start = query.Start, end = query.End, d = end - start;
            if (!(tolerance > 0f) || !(tolerance <= k_MaxTolerance) || store.Count == 0 || !(d.LengthSquared() > 0f))
                return false; // no question this caster answers (Box2D's tolerance is 1.25 mm): the exact sweep's answer stands

            // Every pose the solver measures lies on the sweep, and it stops only where the gap is below T + tolerance: the walk
            // and the culling are an exact sweep's with that inflation up to maxT, whose bounds are never later than the first touch.
            float reachGap = target + tolerance;
            float radius = probe.Radius + reachGap;
            Vector2 reach = probe.HalfExtent + new Vector2(reachGap, reachGap);
            float reachMax = Math.Max(reach.X, reach.Y);
            // A long segment is cut to the sweep's box for precision (ReferenceQuery.ClipSegment), but the solver measures the
            // gap at poses where the probe is still far (its first axis comes from the closest features at the start of the
            // step), and a cut end closest there would be a vertex the segment lacks: a tilted axis, and a stop Box2D never
            // makes. The gap at any pose is at most the box's diagonal, so the closest point lies within that diagonal plus the
            // probe's extent of the pose: cut with the box grown by more than both, and it is always inside the part kept.
            float grow = Math.Abs(d.X) + Math.Abs(d.Y) + 4f * (reach.X + reach.Y) + 0.05f;
            Vector2 clipReach = reach + new Vector2(grow, grow);
            var inv = new Vector2(ReferenceQuery.Inverse(d.X), ReferenceQuery.Inverse(d.Y));
            Span<Vector2> core = stackalloc Vector2[ConvexSweep.k_MaxProbeVertices];
            Span<Vector2> piece = stackalloc Vector2[ConvexSweep.k_MaxTargetVertices];
            Span<Vector2> moved = stackalloc Vector2[ConvexSweep.k_MaxTargetVertices];
            Span<Vector2> sum = stackalloc Vector2[ConvexSweep.k_MaxDifferenceVertices];
            Span<int> stack = stackalloc int[PrimitiveBvh.k_StackSize];
            int coreCount = probe.CopyTo(core);
            Vector2 acrossCore = probe.Across;

            // Beside the exact sweep's contact only other shapes compete (subtrees of that shape alone are not entered): a stop on
            // another piece of the same shape (the next segment of a chain) would move the contact's time within the step, not
            // its surface, and looking for it costs as much as a sweep on dense chains.
            int plainSurface = plainPrimitive >= 0 ? store.SurfaceId[plainPrimitive] : 0;
            float bestT = maxT;
            int bestPrimitive = -1, bestCount = 0;
            Vector2 bestNormal = default, bestPose = default;
            Span<Vector2> bestPiece = stackalloc Vector2[ConvexSweep.k_MaxTargetVertices];
            int top = 0;
            BvhNode[] nodes = index.Node;
            BvhCapsule[] capsules = index.Capsule;
            if ((plainSurface == 0 || capsules[0].SingleSurface != plainSurface) &&
                ReferenceQuery.SlabEntry(nodes[0].Min - reach, nodes[0].Max + reach, start, inv, maxT, out _))
            {
                stack[top++] = 0;
            }
            while (top > 0)
            {
                ref BvhNode node = ref nodes[stack[--top]];
                if (node.Count == 0)
                {
                    for (int child = node.First; child <= node.First + 1; child++)
                    {
                        if ((plainSurface == 0 || capsules[child].SingleSurface != plainSurface) &&
                            ReferenceQuery.ChildEntry(ref nodes[child], ref capsules[child], start, reach, inv, core, coreCount, acrossCore, radius, d,
                                maxT, reachMax, out _))
                        {
                            stack[top++] = child;
                        }
                    }
                    continue;
                }

                for (int k = node.First; k < node.First + node.Count; k++)
                {
                    int p = index.Order[k];
                    if (store.SurfaceId[p] == plainSurface ||
                        !ReferenceQuery.SlabEntry(store.Min[p] - reach, store.Max[p] + reach, start, inv, maxT, out _) ||
                        !MayComeWithin(store, p, start, d, core, coreCount, acrossCore, radius, reachMax, maxT))
                    {
                        continue;
                    }

                    // The contact's own primitive (skipped with its shape) is solved below, only if another one stops first.
                    if (!Stops(store, p, probe.Radius, start, d, clipReach, target, tolerance, core, coreCount, piece, moved, sum,
                            out EngineTimeOfImpact solver, out int n) || !(solver.Fraction < bestT))
                    {
                        continue;
                    }
                    bestT = solver.Fraction;
                    bestPrimitive = p;
                    bestNormal = solver.Normal;
                    bestPose = solver.Pose;
                    bestCount = n;
                    piece.Slice(0, n).CopyTo(bestPiece);
                }
            }

            if (bestPrimitive < 0)
                return false;
            if (plainPrimitive >= 0 && Stops(store, plainPrimitive, probe.Radius, start, d, clipReach, target, tolerance, core, coreCount, piece, moved, sum,
                    out EngineTimeOfImpact plain, out _) && !(bestT < plain.Fraction))
            {
                return false; // the engine stops on the exact sweep's primitive first: its contact stands
            }

            // The contact point of the stop, found once: the piece's supporting feature toward the probe there.
            for (int i = 0; i < bestCount; i++)
                moved[i] = bestPiece[i] - bestPose;
            Vector2 point = bestPose + ContactFeatures.Point(moved, bestCount, store.Radius[bestPrimitive], core, coreCount, Vector2.Zero, bestNormal);
            hit = CastHit.TimeOfImpactStop(start + point, bestNormal, start + bestPose, bestT, store.SurfaceId[bestPrimitive]);
            return true;
        }

        /// <summary>
        /// Runs the solver for primitive <paramref name="p"/> over the sweep (<paramref name="start"/> + t·<paramref name="d"/>):
        /// true when it stops inside the sweep, on the front of a one-sided chain. <paramref name="piece"/> keeps the primitive
        /// relative to the start (a segment cut to the box grown by <paramref name="clipReach"/>), <paramref name="n"/> its count.
        /// </summary>
        static bool Stops(PrimitiveStore store, int p, float probeRadius, Vector2 start, Vector2 d, Vector2 clipReach, float target, float tolerance,
            Span<Vector2> core, int coreCount, Span<Vector2> piece, Span<Vector2> moved, Span<Vector2> sum, out EngineTimeOfImpact solver, out int n)
        {
            solver = default;
            n = store.VertexCount[p];
            int first = store.First[p];
            if (n == 2)
            {
                if (!ReferenceQuery.ClipSegment(store.Points[first], store.Points[first + 1], start, d, clipReach, piece))
                    return false;
            }
            else
            {
                for (int i = 0; i < n; i++)
                    piece[i] = store.Points[first + i] - start;
            }

            float radii = store.Radius[p] + probeRadius;
            solver = new EngineTimeOfImpact(Vector2.Zero, d, target, tolerance);
            while (solver.Next(out Vector2 pose))
            {
                // The piece relative to the probe centre at the pose, grown by the probe's core: its distance from the origin
                // less both radii is the gap.
                for (int i = 0; i < n; i++)
                    moved[i] = piece[i] - pose;
                int count = ConvexSweep.MinkowskiSum(moved, n, core, coreCount, sum);
                float distance = ConvexDistance.FromOrigin(sum, count, ConvexDistance.IsProper(sum, count), d, out Vector2 normal);
                solver.Measure(distance - radii, normal);
            }

            // A one-sided chain is touched only from its front.
            return solver.Stopped && (!store.OneSided[p] || Vector2.Dot(solver.Normal, new Vector2(piece[0].Y - piece[1].Y, piece[1].X - piece[0].X)) > 0f);
        }

        /// <summary>
        /// False when the probe core, grown by <paramref name="radius"/>, cannot reach primitive <paramref name="p"/> along the
        /// sweep up to <paramref name="maxT"/>: the bounds an exact sweep culls with (a segment's own bound under a capsule core, the bounding disc of a
        /// primitive small beside the probe, the capsule around a segment for a round probe).
        /// </summary>
        static bool MayComeWithin(PrimitiveStore store, int p, Vector2 start, Vector2 d, Span<Vector2> core, int coreCount, Vector2 acrossCore,
            float radius, float reachMax, float maxT)
        {
            int n = store.VertexCount[p];
            int first = store.First[p];
            float bound = store.BoundRadius[p];
            if (n == 2 && coreCount == 2)
            {
                Vector2 a = store.Points[first], b = store.Points[first + 1];
                return CapsuleBound.ParallelogramEntry(a - start, b - start, ReferenceQuery.UnitNormal(b - a), store.Radius[p] + radius, core, acrossCore, d, maxT,
                    out _);
            }
            if (n == 2 && coreCount == 1)
                return CapsuleBound.Entry(store.Points[first] - start, store.Points[first + 1] - start, store.Radius[p] + radius, d, maxT, out _);
            return !(coreCount <= 2 && bound < ReferenceQuery.k_SmallPrimitive * reachMax) ||
                CapsuleBound.DiscEntry(store.BoundCenter[p] - start, bound + radius, core, coreCount, d, maxT, out _);
        }
    }
}
