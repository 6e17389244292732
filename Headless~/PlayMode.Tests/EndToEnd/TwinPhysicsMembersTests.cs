using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The twin's Rigidbody2D.constraints, IsTouching, layer collision matrix and PolygonCollider2D against the Scripting
    /// Reference: a frozen axis keeps its coordinate, touching starts with the step that sends OnCollisionEnter2D, ignored layer
    /// pairs pass through each other (triggers too) while other pairs still collide, and polygon paths collide where their
    /// outline is. Truth from closed forms (free fall under Box2D's semi-implicit Euler step) and the scene's geometry.
    /// </summary>
    public sealed class TwinPhysicsMembersTests : PhysicsWorldFixture
    {
        sealed class TriggerCounter : MonoBehaviour
        {
            public int Entered;
            void OnTriggerEnter2D(Collider2D other) => Entered++;
        }

        Rigidbody2D CreateBall(string name, Vector2 position, Vector2 velocity, int layer = 0)
        {
            GameObject go = Create(name, position);
            go.layer = layer;
            Rigidbody2D body = go.AddComponent<Rigidbody2D>();
            body.SetLinearVelocity(velocity);
            go.AddComponent<CircleCollider2D>().radius = 0.5f;
            return body;
        }

        // Box2D's step: v += g·h, then x += v·h. After n steps from rest-free start v0: x_n = x0 + n·h·v0 + h²·g·n(n+1)/2.
        static float FreeFall(float x0, float v0, float g, int n) => x0 + n * Step * v0 + Step * Step * g * n * (n + 1) / 2f;

        static void Simulate(int steps)
        {
            for (int i = 0; i < steps; i++)
                Physics2D.Simulate(Step);
        }

        [Test]
        public void Constraints_FreezePositionX_KeepsXWhileFalling()
        {
            Rigidbody2D body = CreateBall("Body", new Vector2(1f, 10f), new Vector2(3f, 2f));
            body.constraints = RigidbodyConstraints2D.FreezePositionX;
            Sync();
            Simulate(25);
            Assert.That(body.position.x, Is.EqualTo(1f).Within(1e-5f), "x frozen");
            Assert.That(body.GetLinearVelocity().x, Is.EqualTo(0f), "no velocity along the frozen axis");
            Assert.That(body.position.y, Is.EqualTo(FreeFall(10f, 2f, Gravity.y, 25)).Within(1e-3f), "y falls freely");
            Assert.That(body.transform.position.x, Is.EqualTo(1f).Within(1e-5f), "the transform follows the body");
        }

        [Test]
        public void Constraints_FreezePositionY_KeepsYAndMovesAlongX()
        {
            Rigidbody2D body = CreateBall("Body", new Vector2(0f, 5f), new Vector2(2f, 4f));
            body.constraints = RigidbodyConstraints2D.FreezePositionY;
            Sync();
            Simulate(30);
            Assert.That(body.position.y, Is.EqualTo(5f).Within(1e-5f), "y frozen against gravity");
            Assert.That(body.position.x, Is.EqualTo(FreeFall(0f, 2f, 0f, 30)).Within(1e-4f), "x moves at its velocity");
        }

        [Test]
        public void Constraints_FreezeRotation_IsFreezeRotationFlag()
        {
            Rigidbody2D body = CreateBall("Body", new Vector2(0f, 5f), Vector2.zero);
            Assert.That(body.constraints, Is.EqualTo(RigidbodyConstraints2D.None), "default");
            body.freezeRotation = true;
            Assert.That(body.constraints, Is.EqualTo(RigidbodyConstraints2D.FreezeRotation));
            body.constraints = RigidbodyConstraints2D.FreezeAll;
            Assert.That(body.freezeRotation, Is.True);
            body.constraints = RigidbodyConstraints2D.FreezePositionX;
            Assert.That(body.freezeRotation, Is.False, "clearing the flag frees rotation");
        }

        [Test]
        public void Constraints_FreezeRotation_BoxDroppedOnItsCornerDoesNotTurn()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            float[] turned = new float[2];
            for (int frozen = 0; frozen < 2; frozen++)
            {
                GameObject go = Create("Box" + frozen, new Vector2(10f * frozen - 5f, 1.5f));
                go.transform.eulerAngles = new Vector3(0f, 0f, 30f);
                Rigidbody2D body = go.AddComponent<Rigidbody2D>();
                go.AddComponent<BoxCollider2D>();
                if (frozen == 1)
                    body.constraints = RigidbodyConstraints2D.FreezeRotation;
                Sync();
                Simulate(60);
                turned[frozen] = (float)System.Math.Abs(System.Math.IEEERemainder(body.rotation - 30.0, 360.0));
            }
            Assert.That(turned[0], Is.GreaterThan(5f), "a free box tips over on its corner");
            Assert.That(turned[1], Is.EqualTo(0f).Within(1e-4f), "a FreezeRotation box keeps its angle");
        }

        [Test]
        public void IsTouching_FalseBeforeLanding_TrueFromTheStepThatSendsEnter()
        {
            BoxCollider2D ground = CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            Rigidbody2D body = CreateBall("Body", new Vector2(0f, 2f), Vector2.zero);
            Collider2D ball = body.GetComponent<CircleCollider2D>();
            ContactRecorder recorder = body.gameObject.AddComponent<ContactRecorder>();
            Sync();
            Assert.That(body.IsTouching(ground), Is.False, "before any step");
            int call = 0;
            while (recorder.Entries.Count == 0 && call < MaxSimulatedSteps)
            {
                Assert.That(body.IsTouching(ground) || ball.IsTouching(ground), Is.False, $"touching before the Enter of call {call + 1}");
                recorder.CurrentStep = ++call;
                Physics2D.Simulate(Step);
            }
            Assert.That(recorder.Entries.Count, Is.EqualTo(1), "landed");
            Assert.That(call, Is.GreaterThan(1), "it fell for a while first");
            Assert.That(body.IsTouching(ground), Is.True, "Rigidbody2D.IsTouching after the step that sent OnCollisionEnter2D");
            Assert.That(ball.IsTouching(ground) && ground.IsTouching(ball), Is.True, "Collider2D.IsTouching, both ways");
            Assert.That(body.IsTouching(ball), Is.False, "a body's own collider is not a contact");
        }

        [Test]
        public void IgnoreLayerCollision_IgnoredPairPassesThrough_OtherPairsCollide()
        {
            const int k_Ghost = 8, k_Floor = 9;
            Assert.That(Physics2D.GetIgnoreLayerCollision(k_Ghost, k_Floor), Is.False, "every pair collides by default");
            Physics2D.IgnoreLayerCollision(k_Ghost, k_Floor);
            Assert.That(Physics2D.GetIgnoreLayerCollision(k_Floor, k_Ghost), Is.True, "the matrix is symmetric");
            BoxCollider2D floor = CreateBox("Floor", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            floor.gameObject.layer = k_Floor;
            Rigidbody2D ghost = CreateBall("Ghost", new Vector2(-3f, 1f), Vector2.zero, k_Ghost);
            Rigidbody2D solid = CreateBall("Solid", new Vector2(3f, 1f), Vector2.zero);
            ContactRecorder ghostContacts = ghost.gameObject.AddComponent<ContactRecorder>();
            Sync();
            Simulate(60);
            Assert.That(ghostContacts.Entries, Is.Empty, "no OnCollisionEnter2D for an ignored pair");
            Assert.That(ghost.position.y, Is.EqualTo(FreeFall(1f, 0f, Gravity.y, 60)).Within(1e-3f), "the ghost falls through the floor");
            Assert.That(solid.position.y, Is.EqualTo(0.5f).Within(0.02f), "a layer-0 body rests on the same floor");
        }

        [Test]
        public void IgnoreLayerCollision_AppliesToTriggersAndCanBeUndone()
        {
            const int k_Ghost = 8, k_Zone = 12;
            BoxCollider2D zone = CreateBox("Zone", new Vector2(0f, 0f), new Vector2(4f, 1f));
            zone.isTrigger = true;
            zone.gameObject.layer = k_Zone;
            Rigidbody2D ghost = CreateBall("Ghost", new Vector2(0f, 3f), Vector2.zero, k_Ghost);
            TriggerCounter counter = ghost.gameObject.AddComponent<TriggerCounter>();
            Physics2D.IgnoreLayerCollision(k_Ghost, k_Zone, true);
            Sync();
            Simulate(50);
            Assert.That(counter.Entered, Is.Zero, "no OnTriggerEnter2D through an ignored trigger");

            Physics2D.IgnoreLayerCollision(k_Ghost, k_Zone, false);
            ghost.position = new Vector2(0f, 3f);
            ghost.SetLinearVelocity(Vector2.zero);
            Simulate(50);
            Assert.That(counter.Entered, Is.EqualTo(1), "the pair meets again once no longer ignored");
        }

        [Test]
        public void IgnoreLayerCollision_ChangingALayerAppliesTheMatrix()
        {
            Physics2D.IgnoreLayerCollision(3, 4);
            CreateBox("Floor", new Vector2(0f, -0.5f), new Vector2(20f, 1f)).gameObject.layer = 4;
            Rigidbody2D body = CreateBall("Body", new Vector2(0f, 1f), Vector2.zero);
            body.gameObject.layer = 3; // after its fixtures exist
            Sync();
            Simulate(40);
            Assert.That(body.position.y, Is.LessThan(-1f), "moved onto an ignored layer, the body falls through");
        }

        [Test]
        public void IgnoreLayerCollision_LayerOutOfRange_Throws()
        {
            Assert.That(() => Physics2D.IgnoreLayerCollision(0, 32), Throws.TypeOf<System.ArgumentOutOfRangeException>());
            Assert.That(() => Physics2D.GetIgnoreLayerCollision(-1, 0), Throws.TypeOf<System.ArgumentOutOfRangeException>());
        }

        [Test]
        public void PolygonCollider2D_Paths_SetGetCount()
        {
            PolygonCollider2D polygon = Create("Polygon", Vector2.zero).AddComponent<PolygonCollider2D>();
            Vector2[] triangle = { new Vector2(0f, 0f), new Vector2(1f, 0f), new Vector2(0f, 1f) };
            polygon.points = triangle;
            polygon.SetPath(2, new List<Vector2> { new Vector2(5f, 0f), new Vector2(6f, 0f), new Vector2(6f, 1f), new Vector2(5f, 1f) });
            Assert.That(polygon.pathCount, Is.EqualTo(3), "SetPath(2) adds paths up to 2");
            Assert.That(polygon.GetPath(0), Is.EqualTo(triangle));
            Assert.That(polygon.GetPath(1), Is.Empty);
            Assert.That(polygon.GetTotalPointCount(), Is.EqualTo(7));
            var read = new List<Vector2>();
            Assert.That(polygon.GetPath(2, read), Is.EqualTo(4));
            polygon.pathCount = 1;
            Assert.That(polygon.GetTotalPointCount(), Is.EqualTo(3));
            Assert.That(() => polygon.GetPath(1), Throws.TypeOf<System.ArgumentOutOfRangeException>());
        }

        // An L-shaped (concave) floor: the low leg's top at y = 0 for x < 0, the high leg's at y = 2 for x in [0, 2].
        [TestCase(-2f, 0f, TestName = "PolygonCollider2D_ConcaveL_BallRestsOnLowLeg")]
        [TestCase(1f, 2f, TestName = "PolygonCollider2D_ConcaveL_BallRestsOnHighLeg")]
        public void PolygonCollider2D_ConcaveL_BallRestsOnTheOutline(float x, float top)
        {
            PolygonCollider2D polygon = Create("L", Vector2.zero).AddComponent<PolygonCollider2D>();
            polygon.points = new[] { new Vector2(-4f, -1f), new Vector2(2f, -1f), new Vector2(2f, 2f), new Vector2(0f, 2f), new Vector2(0f, 0f), new Vector2(-4f, 0f) };
            Rigidbody2D ball = CreateBall("Ball", new Vector2(x, 4f), Vector2.zero);
            Sync();
            Simulate(150);
            // Box2D rests a circle on a polygon at its radius plus the polygon's skin, within its linear slop (0.005).
            Assert.That(ball.position.y, Is.EqualTo(top + 0.5f + 0.01f).Within(0.006f));
            Assert.That(ball.position.x, Is.EqualTo(x).Within(1e-3f), "no push sideways from the pieces' inner edges");
        }

        [Test]
        public void PolygonCollider2D_RaycastHitsTheConcaveOutline()
        {
            PolygonCollider2D polygon = Create("L", new Vector2(1f, 0f)).AddComponent<PolygonCollider2D>();
            polygon.points = new[] { new Vector2(-4f, -1f), new Vector2(2f, -1f), new Vector2(2f, 2f), new Vector2(0f, 2f), new Vector2(0f, 0f), new Vector2(-4f, 0f) };
            Sync();
            RaycastHit2D low = Ray(new Vector2(-1f, 5f), Vector2.down);
            RaycastHit2D side = Ray(new Vector2(-3f, 1f), Vector2.right);
            Assert.That(low.collider, Is.SameAs(polygon));
            Assert.That(low.point.y, Is.EqualTo(0f).Within(1e-4f), "down onto the low leg's top (x = −1 is left of the step at x = 1)");
            Assert.That(side.point.x, Is.EqualTo(1f).Within(1e-4f), "sideways into the step's face");
            Assert.That(side.normal.x, Is.EqualTo(-1f).Within(1e-4f));
        }

        static RaycastHit2D Ray(Vector2 origin, Vector2 direction)
        {
            var hits = new RaycastHit2D[1];
            return Physics2D.defaultPhysicsScene.Raycast(origin, direction, 100f, hits) > 0 ? hits[0] : default;
        }

        [Test]
        public void PolygonCollider2D_SelfCrossingPath_LogsOneError()
        {
            LogAssert.Expect(LogType.Error, new System.Text.RegularExpressions.Regex("crosses itself"));
            PolygonCollider2D polygon = Create("Bowtie", Vector2.zero).AddComponent<PolygonCollider2D>();
            polygon.points = new[] { new Vector2(0f, 0f), new Vector2(2f, 2f), new Vector2(2f, 0f), new Vector2(0f, 2f), new Vector2(-1f, 3f) };
        }
    }
}
