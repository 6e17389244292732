using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using NUnit.Framework;
using Touchdown.Box2D;

namespace Touchdown.Conformance
{
    /// <summary>
    /// The core's account of Box2D's time-of-impact solver against <c>b2TimeOfImpact</c> itself, on sweeps built to end near
    /// the solver's target: a circle, box or capsule translating past an edge, a convex polygon or a circle, with most
    /// passes nearly tangential and many past a vertex, where the solver's separating axes decide. Seeded; a failure names
    /// the seed and the case.
    /// </summary>
    public class TimeOfImpactSolverTests : RequiresBox2D
    {
        const int k_Seed = 20261218;
        const int k_Cases = 20000;
        const float k_Tolerance = 0.25f * 0.005f;

        // Verdicts that may differ from Box2D's: float rounding where the solver's tests sit on their thresholds (Box2D
        // warm-starts its distance queries and evaluates its axes from transforms, the core from gaps). The seeded runs show
        // 1 (solver) and 0 (caster) in about 14 600 sweeps; the distance rule alone is wrong in about 1 800.
        const int k_AllowedDisagreements = 4;

        /// <summary>
        /// <see cref="EngineTimeOfImpact"/> fed <c>b2Distance</c> gaps stops inside the sweep where <c>b2TimeOfImpact</c>
        /// reports touching before the end, at the same time; many of those stops are passes where the true gap never gets
        /// below the target less the tolerance, which the plain distance rule misses.
        /// </summary>
        [Test]
        public void Solver_FedBox2DGaps_StopsWhereBox2DStops()
        {
            var rng = new Random(k_Seed);
            var times = new List<float>();
            int cases = 0, disagreements = 0, beyondDistanceRule = 0;
            string firstDisagreement = null;
            for (int i = 0; i < k_Cases; i++)
            {
                SweepCase c = SweepCase.Make(rng);
                if (!c.IsUsable)
                    continue;
                cases++;
                bool box2d = c.Box2DStops(out float tBox2D);
                var solver = new EngineTimeOfImpact(c.Start, c.End, c.CoreTarget, k_Tolerance);
                while (solver.Next(out Vector2 pose))
                    solver.Measure(c.CoreDistance(pose, out Vector2 normal, out _), normal);
                if (solver.Stopped != box2d)
                {
                    disagreements++;
                    firstDisagreement ??= $"case {i}: {c}; Box2D {Verdict(box2d, tBox2D)}, core {Verdict(solver.Stopped, solver.Fraction)}";
                    continue;
                }

                if (!box2d)
                    continue;
                times.Add(Math.Abs(solver.Fraction - tBox2D));
                if (!(c.MinCoreDistance() < c.CoreTarget - k_Tolerance))
                    beyondDistanceRule++;
            }

            TestContext.Progress.WriteLine($"b2TimeOfImpact vs the core's solver on b2Distance gaps (seed {k_Seed}): {cases} sweeps, "
                + $"{disagreements} verdicts differ, {times.Count} stops ({beyondDistanceRule} the distance rule misses), {Spread(times)}"
                + (firstDisagreement != null ? "; first difference " + firstDisagreement : ""));
            Assert.That(disagreements, Is.LessThanOrEqualTo(k_AllowedDisagreements), $"seed {k_Seed}: {firstDisagreement}");
            Assert.That(times.Count, Is.GreaterThan(cases / 2), "too few stops to test");
            Assert.That(beyondDistanceRule, Is.GreaterThan(500), "too few stops that only the solver's axes make");
            Assert.That(Percentile(times, 0.99), Is.LessThan(1e-4f), "stop times differ from b2TimeOfImpact's");
        }

        /// <summary>
        /// A <see cref="ReferenceCaster"/> asked the time-of-impact question over the same geometry (Box2D's radii mapped as
        /// <see cref="BodyMapping"/> maps them) reports a contact where <c>b2TimeOfImpact</c> stops inside the sweep and none
        /// where it does not; where only the solver's axes stop the probe, the hit is the stop itself, at Box2D's time.
        /// </summary>
        [Test]
        public void ReferenceCaster_AskedTheImpactQuestion_AnswersAsBox2D()
        {
            var rng = new Random(k_Seed + 1);
            var times = new List<float>();
            int cases = 0, disagreements = 0, plainStops = 0;
            string firstDisagreement = null;
            float target = EngineContact.ToiSeparation(BodyMapping.ContactOffset);
            float tolerance = Math.Min(EngineContact.k_ToiTolerance, target);
            for (int i = 0; i < k_Cases; i++)
            {
                SweepCase c = SweepCase.Make(rng);
                if (!c.IsUsable)
                    continue;
                cases++;
                bool box2d = c.Box2DStops(out float tBox2D);
                var caster = new ReferenceCaster(c.ReferenceWorld(), c.ReferenceProbe());
                bool hit = caster.Cast(SweepQuery.TimeOfImpact(c.Start, c.End, target - tolerance, tolerance, 0f, 0f), out CastHit h) && !h.StartedInside;
                if (hit != box2d)
                {
                    disagreements++;
                    firstDisagreement ??= $"case {i}: {c}; Box2D {Verdict(box2d, tBox2D)}, caster {Verdict(hit, h.Fraction)}";
                }
                else if (hit && h.IsTimeOfImpactStop)
                {
                    times.Add(Math.Abs(h.Fraction - tBox2D));
                }
                else if (hit)
                {
                    plainStops++;
                }
            }

            TestContext.Progress.WriteLine($"b2TimeOfImpact vs ReferenceCaster (seed {k_Seed + 1}): {cases} sweeps, {disagreements} verdicts differ, "
                + $"{plainStops} plain contacts, {times.Count} solver stops, {Spread(times)}"
                + (firstDisagreement != null ? "; first difference " + firstDisagreement : ""));
            Assert.That(disagreements, Is.LessThanOrEqualTo(k_AllowedDisagreements), $"seed {k_Seed + 1}: {firstDisagreement}");
            Assert.That(times.Count, Is.GreaterThan(500), "too few solver stops to test");
            Assert.That(plainStops, Is.GreaterThan(cases / 2), "too few plain contacts to test");
            Assert.That(Percentile(times, 0.99), Is.LessThan(1e-4f), "solver stop times differ from b2TimeOfImpact's");
        }

        /// <summary>
        /// A <see cref="ReferenceCaster"/> asked the time-of-impact question past a ledge's corner and on towards a floor the
        /// exact sweep meets names the surface <c>b2World::SolveTOI</c> would stop the probe on, the earliest of the two
        /// pieces' <c>b2TimeOfImpact</c>: where that is the ledge and the pass stays above T − tolerance, the hit is the solver's
        /// stop there, at Box2D's time.
        /// </summary>
        [Test]
        public void ReferenceCaster_PassingALedgeBeforeAFloor_StopsOnThePieceBox2DStopsOnFirst()
        {
            var rng = new Random(k_Seed + 2);
            var times = new List<float>();
            int cases = 0, disagreements = 0, floorFirst = 0;
            string firstDisagreement = null;
            float target = EngineContact.ToiSeparation(BodyMapping.ContactOffset);
            float tolerance = Math.Min(EngineContact.k_ToiTolerance, target);
            for (int i = 0; i < k_Cases / 4; i++)
            {
                LedgeAndFloorCase c = LedgeAndFloorCase.Make(rng);
                if (!c.IsUsable)
                    continue;
                cases++;
                int box2d = c.Box2DStops(out float tBox2D);
                var caster = new ReferenceCaster(c.ReferenceWorld(), c.ReferenceProbe());
                int surface = caster.Cast(SweepQuery.TimeOfImpact(c.Start, c.End, target - tolerance, tolerance, 0f, 0f), out CastHit h) && !h.StartedInside
                    ? h.SurfaceId
                    : 0;
                if (surface != box2d)
                {
                    disagreements++;
                    firstDisagreement ??= $"case {i}: {c}; Box2D stops on {box2d} at {tBox2D.ToString("R", CultureInfo.InvariantCulture)}, caster on {surface} at "
                        + h.Fraction.ToString("R", CultureInfo.InvariantCulture);
                }
                else if (surface == 1 && h.IsTimeOfImpactStop)
                {
                    times.Add(Math.Abs(h.Fraction - tBox2D)); // (a few passes dip below T − tolerance between the draw's samples: plain contacts)
                }
                else if (surface == 2)
                {
                    floorFirst++;
                }
            }

            TestContext.Progress.WriteLine($"b2TimeOfImpact vs ReferenceCaster past a ledge before a floor (seed {k_Seed + 2}): {cases} sweeps, "
                + $"{disagreements} verdicts differ, {times.Count} ledge stops, {floorFirst} floor contacts, {Spread(times)}"
                + (firstDisagreement != null ? "; first difference " + firstDisagreement : ""));
            Assert.That(disagreements, Is.LessThanOrEqualTo(k_AllowedDisagreements), $"seed {k_Seed + 2}: {firstDisagreement}");
            Assert.That(times.Count, Is.GreaterThan(cases / 2), "too few ledge stops to test");
            Assert.That(floorFirst, Is.GreaterThan(100), "too few floor contacts to test");
            Assert.That(Percentile(times, 0.99), Is.LessThan(1e-4f), "ledge stop times differ from b2TimeOfImpact's");
        }

        static string Verdict(bool stops, float t) => stops ? "stops at " + t.ToString("R", CultureInfo.InvariantCulture) : "no stop";

        static float Percentile(List<float> values, double q)
        {
            if (values.Count == 0)
                return float.NaN;
            values.Sort();
            return values[(int)(q * (values.Count - 1))];
        }

        static string Spread(List<float> times) => string.Format(CultureInfo.InvariantCulture,
            "time difference (fraction of the sweep) median {0:G3}, p99 {1:G3}, max {2:G3}", Percentile(times, 0.5), Percentile(times, 0.99), Percentile(times, 1.0));
    }
}
