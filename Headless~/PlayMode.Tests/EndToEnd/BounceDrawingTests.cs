using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// Drawing through bounces: a ball with a PhysicsMaterial2D of bounciness e is dropped with some sideways speed onto flat
    /// ground; the twin's Box2D then runs the flight and reports every touch through OnCollisionEnter2D. Truth is the engine:
    /// where the ball's centre is at each reported touch (the contact point plus the radius along the contact normal). With
    /// bounces on, the LandingArcRenderer's line and the gizmo's path pass through every one of those centres and the gizmo marks
    /// every contact; with bounces off both stop at the first. Tolerance: the 2 cm the bounce conformance suite allows.
    /// </summary>
    public sealed class BounceDrawingTests : PhysicsWorldFixture
    {
        const float k_Tolerance = 0.02f;
        const float k_Radius = 0.25f;
        const float k_Bounciness = 0.6f;
        const int k_Bounces = 2;                // three contacts: impact speeds ≈ 8.9, 5.3 and 3.2 m/s, all above the 1 m/s threshold
        const int k_SameTouchSteps = 3;         // messages this few steps apart belong to one touch (see RunEngine)
        const float k_MarkerReach = 0.3f;       // a contact marker's outline lies within this of its point (handle size 1 in the twin)
        static readonly Vector2 k_Start = new Vector2(-3f, 4f);
        static readonly Vector2 k_Velocity = new Vector2(1.5f, 0f);

        [Test]
        public void ArcRenderer_BouncesOn_LinePassesThroughEveryEngineContact()
        {
            LandingPredictor ball = CreateBall();
            LineRenderer line = CreateRenderer(ball, k_Bounces, out LandingArcRenderer renderer);
            Sync();

            Assert.That(renderer.Refresh(), Is.True, "a landing is shown");
            List<Vector3> positions = Positions(line);
            Assert.That(positions.Count, Is.LessThanOrEqualTo(renderer.MaxLinePoints), "thinned to the line budget");
            Assert.That(renderer.Contacts.Length, Is.EqualTo(k_Bounces + 1), $"status {renderer.BounceResult.Status}");
            System.Numerics.Vector2 last = renderer.Contacts[k_Bounces].Contact.Point;
            var lastPoint = new Vector2(last.X, last.Y);

            List<ContactRecorder.Entry> engine = RunEngine(ball, k_Bounces + 1);
            for (int k = 0; k <= k_Bounces; k++)
            {
                Vector2 centre = CentreAt(engine[k]);
                Assert.That(DistanceToPolyline(centre, positions), Is.LessThanOrEqualTo(k_Tolerance),
                    $"contact {k + 1}: the line misses the ball's centre {centre} at the engine's touch {engine[k].Point}");
            }
            Assert.That(((Vector2)positions[positions.Count - 1] - CentreAt(engine[k_Bounces])).magnitude, Is.LessThanOrEqualTo(k_Tolerance),
                "the line ends at the last contact");
            Assert.That((lastPoint - engine[k_Bounces].Point).magnitude, Is.LessThanOrEqualTo(k_Tolerance), "the marker's contact is the engine's last");
        }

        [Test]
        public void ArcRenderer_BouncesOff_LineStopsAtTheFirstEngineContact()
        {
            LandingPredictor ball = CreateBall();
            LineRenderer line = CreateRenderer(ball, 0, out LandingArcRenderer renderer);
            Sync();

            Assert.That(renderer.Refresh(), Is.True, "a landing is shown");
            List<Vector3> positions = Positions(line);
            Assert.That(renderer.Contacts.Length, Is.EqualTo(0), "no contact sequence with bounces off");

            List<ContactRecorder.Entry> engine = RunEngine(ball, 2);
            Assert.That(((Vector2)positions[positions.Count - 1] - CentreAt(engine[0])).magnitude, Is.LessThanOrEqualTo(k_Tolerance),
                "the line ends at the engine's first touch");
            Assert.That(DistanceToPolyline(CentreAt(engine[1]), positions), Is.GreaterThan(10f * k_Tolerance),
                "the line does not go on to the second touch");
        }

        [Test]
        public void Gizmo_PreviewBouncesOn_PathPassesThroughAndMarksEveryEngineContact()
        {
            LandingPredictor ball = CreateBall();
            ball.PreviewBounces = k_Bounces;
            Sync();
            // The gizmo draws its path first, one segment per pair of points: the point count comes from the same prediction.
            var arc = new Vector3[4096];
            var contacts = new BounceContact[k_Bounces + 1];
            BounceResult result = ball.PredictBounces(ball.Body.position, ball.Body.GetLinearVelocity(), contacts, k_Bounces + 1, arc, out int count);
            Assert.That(result.Count, Is.EqualTo(k_Bounces + 1), $"status {result.Status}");

            List<DrawCall> gizmos = GizmoDraw.Selected(ball).FindAll(c => c.Source == DrawSource.Gizmos);
            Assert.That(gizmos.Count, Is.GreaterThan(count - 1), "the path and the markers");
            List<DrawCall> path = gizmos.GetRange(0, count - 1);
            List<DrawCall> marks = gizmos.GetRange(count - 1, gizmos.Count - (count - 1));

            List<ContactRecorder.Entry> engine = RunEngine(ball, k_Bounces + 1);
            for (int k = 0; k <= k_Bounces; k++)
            {
                Vector2 centre = CentreAt(engine[k]);
                Vector2 point = engine[k].Point;
                Assert.That(DistanceToSegments(centre, path), Is.LessThanOrEqualTo(k_Tolerance),
                    $"contact {k + 1}: the path misses the ball's centre {centre}");
                Assert.That(marks.Exists(c => ((Vector2)c.From - point).magnitude <= k_MarkerReach), Is.True,
                    $"contact {k + 1}: a marker at the engine's touch {point}");
            }
        }

        [Test]
        public void Gizmo_PreviewBouncesOff_PathStopsAtTheFirstEngineContact()
        {
            LandingPredictor ball = CreateBall();
            Sync();
            var arc = new Vector3[4096];
            Assert.That(ball.TryPredictLanding(ball.Body.position, ball.Body.GetLinearVelocity(), out _, arc, out int count), Is.True);

            List<DrawCall> gizmos = GizmoDraw.Selected(ball).FindAll(c => c.Source == DrawSource.Gizmos);
            List<DrawCall> path = gizmos.GetRange(0, count - 1);
            List<DrawCall> marks = gizmos.GetRange(count - 1, gizmos.Count - (count - 1));

            List<ContactRecorder.Entry> engine = RunEngine(ball, 2);
            Assert.That(((Vector2)path[path.Count - 1].To - CentreAt(engine[0])).magnitude, Is.LessThanOrEqualTo(k_Tolerance),
                "the path ends at the engine's first touch");
            Assert.That(DistanceToSegments(CentreAt(engine[1]), path), Is.GreaterThan(10f * k_Tolerance), "the path does not go on");
            Assert.That(marks.Exists(c => ((Vector2)c.From - engine[1].Point).magnitude <= k_MarkerReach), Is.False,
                "no marker at the second touch");
        }

        LandingPredictor CreateBall()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            LandingPredictor ball = CreateBody("Ball", k_Start, k_Velocity);
            CircleCollider2D circle = AddCircle(ball, k_Radius);
            // No friction (mixed with the ground's as √(f₁f₂) = 0): the ball keeps its sideways speed and each bounce lands farther on.
            circle.sharedMaterial = new PhysicsMaterial2D("Bouncy") { friction = 0f, bounciness = k_Bounciness };
            ball.Body.collisionDetectionMode = CollisionDetectionMode2D.Continuous;
            ball.Body.freezeRotation = true; // the sequence is exact for frozen rotation
            return ball;
        }

        LineRenderer CreateRenderer(LandingPredictor ball, int bounces, out LandingArcRenderer renderer)
        {
            GameObject display = Create("Arc", Vector2.zero);
            LineRenderer line = display.AddComponent<LineRenderer>();
            renderer = display.AddComponent<LandingArcRenderer>();
            renderer.Predictor = ball;
            renderer.Bounces = bounces;
            renderer.MaxLinePoints = 24; // far fewer than the path's points: thinning must keep the contacts
            return line;
        }

        // Steps the engine from the state the predictions read until it has reported `touches` separate touches. Should Box2D end
        // and begin a contact again while resolving one touch (messages a step or two apart), the touch is the first message of
        // that run: the flights between these bounces last half a second or more.
        static List<ContactRecorder.Entry> RunEngine(LandingPredictor ball, int touches)
        {
            ContactRecorder recorder = ball.gameObject.AddComponent<ContactRecorder>();
            var distinct = new List<ContactRecorder.Entry>();
            int last = 0;
            for (int call = 1; call <= MaxSimulatedSteps && distinct.Count < touches; call++)
            {
                recorder.CurrentStep = call;
                Physics2D.Simulate(Step);
                foreach (ContactRecorder.Entry entry in recorder.Entries)
                {
                    if (distinct.Count == 0 || entry.Step - last > k_SameTouchSteps)
                        distinct.Add(entry);
                    last = entry.Step;
                }
                recorder.Entries.Clear();
            }
            Assert.That(distinct.Count, Is.GreaterThanOrEqualTo(touches), "the engine reported fewer touches");
            return distinct;
        }

        // The ball's centre at a reported touch: the normal points from the ground toward the body.
        static Vector2 CentreAt(in ContactRecorder.Entry touch) => touch.Point + touch.Normal * k_Radius;

        static List<Vector3> Positions(LineRenderer line)
        {
            var positions = new List<Vector3>();
            for (int i = 0; i < line.positionCount; i++)
                positions.Add(line.GetPosition(i));
            Assert.That(positions.Count, Is.GreaterThanOrEqualTo(2), "a line is shown");
            return positions;
        }

        static float DistanceToPolyline(Vector2 p, List<Vector3> points)
        {
            float best = float.PositiveInfinity;
            for (int i = 0; i + 1 < points.Count; i++)
                best = System.Math.Min(best, DistanceToSegment(p, points[i], points[i + 1]));
            return best;
        }

        static float DistanceToSegments(Vector2 p, List<DrawCall> segments)
        {
            float best = float.PositiveInfinity;
            foreach (DrawCall c in segments)
                best = System.Math.Min(best, DistanceToSegment(p, c.From, c.To));
            return best;
        }

        static float DistanceToSegment(Vector2 p, Vector2 a, Vector2 b)
        {
            Vector2 ab = b - a;
            float lengthSquared = Vector2.Dot(ab, ab);
            float t = lengthSquared > 0f ? System.Math.Clamp(Vector2.Dot(p - a, ab) / lengthSquared, 0f, 1f) : 0f;
            return (a + ab * t - p).magnitude;
        }
    }
}
