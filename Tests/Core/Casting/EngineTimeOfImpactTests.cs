using System;
using System.Numerics;
using NUnit.Framework;

namespace Touchdown.Tests
{
    /// <summary>
    /// Box2D's time-of-impact solver as the core follows it, on a point probe sliding down across the end vertex of the
    /// ground segment (−1, 0)–(0, 0), where every step of the solver is worked out by hand: the first axis is the segment's
    /// normal, so the axis separation is the height y(t); where y(1) is below T − tolerance, the first bisection step t = ½
    /// has y within the tolerance of T, the pose there is right above the vertex, and its gap is y(½). Also the same question
    /// put to a <see cref="ReferenceCaster"/>, and the cases where the solver does not stop.
    /// </summary>
    public class EngineTimeOfImpactTests
    {
        const float k_Target = 0.005f; // T for a 0.02 contact skin: max(linearSlop, 0.02 − 3·linearSlop)
        const float k_Tolerance = 0.00125f;

        // The path (−½, T + 3·tol) → (½, T − 2·tol): at t = ½ the probe is at (0, T + ½·tol), over the vertex.
        static readonly Vector2 s_Start = new Vector2(-0.5f, k_Target + 3f * k_Tolerance);
        static readonly Vector2 s_End = new Vector2(0.5f, k_Target - 2f * k_Tolerance);

        static EngineTimeOfImpact Run(Vector2 start, Vector2 end, Vector2 segmentEnd)
        {
            var solver = new EngineTimeOfImpact(start, end, k_Target, k_Tolerance);
            int measured = 0;
            while (solver.Next(out Vector2 pose))
            {
                Assert.That(++measured, Is.LessThanOrEqualTo(20), "the solver's iteration limit");
                // Distance from a point to the segment (−1, 0)–segmentEnd (on the x axis), closed form.
                float x = Math.Clamp(pose.X, -1f, segmentEnd.X);
                Vector2 away = pose - new Vector2(x, 0f);
                solver.Measure(away.Length(), Vector2.Normalize(away));
            }
            return solver;
        }

        [Test]
        public void PastTheEndVertex_GapNeverBelowTargetLessTolerance_SolverStillStopsAtHalf()
        {
            EngineTimeOfImpact solver = Run(s_Start, s_End, Vector2.Zero);

            Assert.That(solver.Stopped, Is.True);
            Assert.That(solver.Fraction, Is.EqualTo(0.5f));
            Assert.That(solver.Pose.X, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(solver.Normal.Y, Is.EqualTo(1f).Within(1e-5f));
        }

        [Test]
        public void OverALongFace_EndingWithinTheTolerance_LeavesTheContactToTheCollidePhase()
        {
            // The same descent ending at T + ½·tol over a face reaching to x = 1: y(1) is within the tolerance of T, so the
            // solver moves to the end of the sweep, where Box2D leaves the contact to the next collide phase.
            var end = new Vector2(0.5f, k_Target + 0.5f * k_Tolerance);
            EngineTimeOfImpact solver = Run(s_Start, end, new Vector2(1f, 0f));

            Assert.That(solver.Stopped, Is.False);
        }

        [Test]
        public void OverALongFace_EndingBelowTheTolerance_StopsWhereTheHeightIsWithinIt()
        {
            // Face all the way: y(t) = T + 3·tol − 5·tol·t; the bisection step t = ½ has y = T + ½·tol, within the tolerance.
            EngineTimeOfImpact solver = Run(s_Start, s_End, new Vector2(1f, 0f));

            Assert.That(solver.Stopped, Is.True);
            Assert.That(solver.Fraction, Is.EqualTo(0.5f));
            Assert.That(solver.Pose.X, Is.EqualTo(0f).Within(1e-6f));
        }

        [Test]
        public void StartWithinTargetPlusTolerance_IsNoStopOfThisStep()
        {
            var start = new Vector2(-0.5f, k_Target + 0.5f * k_Tolerance);
            EngineTimeOfImpact solver = Run(start, s_End, new Vector2(1f, 0f));

            Assert.That(solver.Stopped, Is.False);
        }

        [Test]
        public void PassingHighAbove_IsSeparated()
        {
            EngineTimeOfImpact solver = Run(new Vector2(-0.5f, 1f), new Vector2(0.5f, 0.9f), Vector2.Zero);

            Assert.That(solver.Stopped, Is.False);
        }

        [Test]
        public void ReferenceCaster_TimeOfImpactQuestionPastTheVertex_ReportsTheSolverStop()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-1f, 0f), Vector2.Zero });
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            bool plain = caster.Cast(new SweepQuery(s_Start, s_End, k_Target - k_Tolerance, false), out _);
            bool asked = caster.Cast(SweepQuery.TimeOfImpact(s_Start, s_End, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out CastHit hit);

            Assert.That(plain, Is.False, "the gap never gets below T − tolerance");
            Assert.That(asked, Is.True);
            Assert.That(hit.IsTimeOfImpactStop, Is.True);
            Assert.That(hit.Fraction, Is.EqualTo(0.5f));
            Assert.That(hit.CenterOfMass.X, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(hit.Point.X, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(hit.Point.Y, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(hit.Normal.Y, Is.EqualTo(1f).Within(1e-4f));
            Assert.That(hit.SurfaceId, Is.EqualTo(1));
        }

        [Test]
        public void ReferenceCaster_TimeOfImpactQuestionWithAPlainContact_AnswersAsTheExactSweep()
        {
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-1f, 0f), new Vector2(1f, 0f) });
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            Assert.That(caster.Cast(new SweepQuery(s_Start, s_End, k_Target - k_Tolerance, false), out CastHit plain), Is.True);
            Assert.That(caster.Cast(SweepQuery.TimeOfImpact(s_Start, s_End, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out CastHit asked), Is.True);
            Assert.That(asked.IsTimeOfImpactStop, Is.False);
            Assert.That(asked.Fraction, Is.EqualTo(plain.Fraction));
            Assert.That(asked.Point, Is.EqualTo(plain.Point));
        }

        [Test]
        public void ReferenceCaster_PassStopBeforeAPlainContactOnAnotherPiece_ReportsTheEarlierStop()
        {
            // The pass above stops the probe at t = ½ over (0, 0). A floor from x = ¼ at y = −0.001 lies just below the end of
            // the path, y(t) = T + 3·tol − 5·tol·t: the exact sweep meets it where y + 0.001 = T − tol, t = 0.96. The floor's own
            // solver cannot stop before the gap to it is below T + tol, which needs x > ¼ − T − tol (t > 0.74). Box2D's TOI
            // phase (b2World::SolveTOI) takes the earliest time of impact of all contacts: the ledge's, at ½.
            var world = new ReferenceWorld();
            int ledge = world.AddEdgeChain(new[] { new Vector2(-1f, 0f), Vector2.Zero });
            world.AddEdgeChain(new[] { new Vector2(0.25f, -0.001f), new Vector2(1f, -0.001f) });
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            bool plain = caster.Cast(new SweepQuery(s_Start, s_End, k_Target - k_Tolerance, false), out CastHit floor);
            bool asked = caster.Cast(SweepQuery.TimeOfImpact(s_Start, s_End, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out CastHit hit);

            Assert.That(plain, Is.True);
            Assert.That(floor.Fraction, Is.EqualTo(0.96f).Within(1e-3f), "the floor's plain contact");
            Assert.That(asked, Is.True);
            Assert.That(hit.IsTimeOfImpactStop, Is.True);
            Assert.That(hit.SurfaceId, Is.EqualTo(ledge));
            Assert.That(hit.Fraction, Is.EqualTo(0.5f));
            Assert.That(hit.Point.X, Is.EqualTo(0f).Within(1e-6f));
        }

        [Test]
        public void ReferenceCaster_PlainContactBeforeAPassStop_AnswersAsTheExactSweep()
        {
            // A ledge at y = 0.004 over x in [−0.3, −0.2] is met plainly before the pass at ½ (the path is 2.9–3.5 mm above it
            // there, below T − tol): its own solver stops before its contact, so the engine stops there first.
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-1f, 0f), Vector2.Zero });
            int step = world.AddEdgeChain(new[] { new Vector2(-0.3f, 0.004f), new Vector2(-0.2f, 0.004f) });
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            Assert.That(caster.Cast(new SweepQuery(s_Start, s_End, k_Target - k_Tolerance, false), out CastHit plain), Is.True);
            Assert.That(caster.Cast(SweepQuery.TimeOfImpact(s_Start, s_End, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out CastHit asked), Is.True);
            Assert.That(plain.SurfaceId, Is.EqualTo(step));
            Assert.That(asked.IsTimeOfImpactStop, Is.False);
            Assert.That(asked.Fraction, Is.EqualTo(plain.Fraction));
            Assert.That(asked.SurfaceId, Is.EqualTo(step));
        }

        [Test]
        public void ReferenceCaster_LongSlopeEndingWithinTheTolerance_DoesNotStop()
        {
            // A point coming down onto the long slope y = x from (−0.2, 0.16) to (−0.003, 0.003): the gap (y − x)/√2 falls
            // linearly from 0.2546 to 0.00424, within the tolerance of T at the end, and the closest point lies inside the slope
            // throughout, so the solver's axis (the slope's normal) gives the gap itself: no stop in this step, the contact is
            // the next collide phase's. The slope is far longer than the sweep's box: cut to that box, the piece's cut end is
            // the point closest to the probe at the start of the step.
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-500f, -500f), new Vector2(500f, 500f) });
            var caster = new ReferenceCaster(world, ProbeShape.Point);
            var start = new Vector2(-0.2f, 0.16f);
            var end = new Vector2(-0.003f, 0.003f);

            bool plain = caster.Cast(new SweepQuery(start, end, k_Target - k_Tolerance, false), out _);
            bool asked = caster.Cast(SweepQuery.TimeOfImpact(start, end, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out CastHit hit);

            Assert.That(plain, Is.False, "the gap never gets below T − tolerance");
            Assert.That(asked, Is.False, $"stopped at {hit.Fraction}");
        }

        [Test]
        public void ReferenceCaster_OneSidedChain_StopsOnlyFromItsFront()
        {
            // A one-sided chain's front is to the left of its direction: up for (−1, 0) → (0, 0). The mirrored path passes below.
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-1f, 0f), Vector2.Zero }, twoSided: false);
            var caster = new ReferenceCaster(world, ProbeShape.Point);
            var mirror = new Vector2(1f, -1f);

            bool fromFront = caster.Cast(SweepQuery.TimeOfImpact(s_Start, s_End, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out CastHit hit);
            bool fromBehind = caster.Cast(SweepQuery.TimeOfImpact(s_Start * mirror, s_End * mirror, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out _);

            Assert.That(fromFront && hit.IsTimeOfImpactStop, Is.True);
            Assert.That(fromBehind, Is.False);
        }

        [Test]
        public void ReferenceCaster_TiltedFaceApproachedHeadOn_EndingInTheToleranceBand_ReportsNoStop()
        {
            // A point closing on the middle of a long edge tilted by 20°, from 0.23 away to T − ½·tol: against a face the
            // solver's axis separation is the distance itself, which never gets below T − tolerance, so Box2D does not stop
            // it (the collide phase of the next step registers it). The start's closest point on the edge lies outside the
            // box an exact sweep clips segments to; a clip that near would stand as a vertex and tilt the first axis.
            var along = new Vector2(MathF.Cos(0.349f), MathF.Sin(0.349f));
            var up = new Vector2(-along.Y, along.X);
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { -10f * along, 10f * along });
            var caster = new ReferenceCaster(world, ProbeShape.Point);
            Vector2 start = 0.23f * up + 0.05f * along, end = (k_Target - 0.5f * k_Tolerance) * up + 0.02f * along;

            bool plain = caster.Cast(new SweepQuery(start, end, k_Target - k_Tolerance, false), out _);
            bool asked = caster.Cast(SweepQuery.TimeOfImpact(start, end, k_Target - k_Tolerance, k_Tolerance, 0f, 0f), out CastHit hit);

            Assert.That(plain, Is.False);
            Assert.That(asked, Is.False, $"reported a stop at {hit.Fraction}");
        }

        [TestCase(float.PositiveInfinity)]
        [TestCase(float.NaN)]
        [TestCase(1e30f)]
        [TestCase(-1f)]
        public void ReferenceCaster_TimeOfImpactQuestionWithAnOddTolerance_AnswersAsTheExactSweep(float tolerance)
        {
            // The vertex pass of the first test, whose stop only the solver makes: an unusable tolerance asks the plain sweep.
            var world = new ReferenceWorld();
            world.AddEdgeChain(new[] { new Vector2(-1f, 0f), Vector2.Zero });
            var caster = new ReferenceCaster(world, ProbeShape.Point);

            Assert.That(caster.Cast(SweepQuery.TimeOfImpact(s_Start, s_End, k_Target - k_Tolerance, tolerance, 0f, 0f), out _), Is.False);
        }
    }
}
