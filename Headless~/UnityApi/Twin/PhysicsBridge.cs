using System;
using System.Collections.Generic;
using Touchdown.Box2D;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace UnityTwin
{
    /// <summary>
    /// The twin's one physics scene: a Box2D 2.4.1 world (through the native shim) holding a body per Rigidbody2D and a static
    /// body per collider without one. It syncs transforms into Box2D, steps it (8 velocity and 3 position iterations, Unity's
    /// defaults), writes the bodies back to their transforms and sends OnCollision*2D / OnTrigger*2D after the step.
    /// </summary>
    internal static partial class PhysicsBridge
    {
        static B2World s_World;
        static readonly List<Rigidbody2D> s_Bodies = new List<Rigidbody2D>();
        static readonly List<Collider2D> s_Colliders = new List<Collider2D>();
        static readonly Dictionary<long, Collider2D> s_ById = new Dictionary<long, Collider2D>();
        static readonly Dictionary<IntPtr, Collider2D> s_ByFixture = new Dictionary<IntPtr, Collider2D>();
        static readonly List<B2ShapeDef> s_Shapes = new List<B2ShapeDef>();
        static readonly Native.PreSolveFilter s_PreSolve = PreSolve;
        static int s_SyncedVersion = -1;
        static bool s_Warned;

        internal static B2World World
        {
            get
            {
                if (s_World == null)
                {
                    s_World = new B2World(new NVector2(Physics2D.gravity.x, Physics2D.gravity.y));
                    s_World.SetPreSolve(s_PreSolve);
                }
                return s_World;
            }
        }

        internal static IReadOnlyList<Collider2D> Colliders => s_Colliders;

        internal static Collider2D ColliderOf(IntPtr fixture) => s_ByFixture.TryGetValue(fixture, out Collider2D c) ? c : null;

        internal static void Reset()
        {
            s_Bodies.Clear();
            s_Colliders.Clear();
            s_ById.Clear();
            s_ByFixture.Clear();
            s_Touching.Clear();
            s_PairCount.Clear();
            s_DisabledPairs.Clear();
            s_World?.Dispose();
            s_World = null;
            s_SyncedVersion = -1;
            s_Warned = false;
            Physics2D.s_Gravity = new Vector2(0f, -9.81f);
            Physics2D.s_MaxTranslationSpeed = 100f;
            Physics2D.s_DefaultContactOffset = 0.01f;
            Physics2D.s_QueriesStartInColliders = true;
            Physics2D.s_QueriesHitTriggers = true;
            Physics2D.s_AutoSyncTransforms = false;
            Physics2D.s_SimulationMode = SimulationMode2D.FixedUpdate;
            PhysicsSwitches.Reset();
            LayerMatrix.Reset();
        }

        // ---- bodies -------------------------------------------------------------------------------------------------

        internal static void AddBody(Rigidbody2D body)
        {
            Transform t = body.transform;
            Vector3 p = t.position;
            body.m_Body = World.CreateBody(B2BodyType.Dynamic, new NVector2(p.x, p.y), AngleOf(t), body.m_InstanceId);
            body.m_SyncedPose = PoseOf(t);
            s_Bodies.Add(body);
            body.ApplyParameters();
            // Colliders already on this GameObject or below move onto the new body.
            foreach (Collider2D c in s_Colliders.ToArray())
            {
                if (c.transform.IsChildOf(t))
                    Rebuild(c);
            }
            MassChanged(body);
        }

        internal static void RemoveBody(Rigidbody2D body)
        {
            s_Bodies.Remove(body);
            var moved = new List<Collider2D>();
            foreach (Collider2D c in s_Colliders)
            {
                if (c.m_Attached == body)
                {
                    DestroyFixtures(c);
                    c.m_Attached = null;
                    moved.Add(c);
                }
            }
            body.m_Body.Destroy();
            body.m_Body = default;
            foreach (Collider2D c in moved)
                Rebuild(c);
        }

        internal static void BodyMoved(Rigidbody2D body) => body.m_Body.SetAwake(true);

        // Unity's default mass is 1 (useAutoMass off) at the colliders' centre of mass: keep Box2D's centre, scale mass and inertia.
        internal static void MassChanged(Rigidbody2D body)
        {
            if (body.m_Body.Handle == IntPtr.Zero)
                return;
            body.m_Body.ResetMass();
            Native.BodyState s = body.m_Body.State;
            if (body.bodyType != RigidbodyType2D.Dynamic || !(s.Mass > 0f))
                return;
            float c = (float)Math.Cos(-s.Angle), sn = (float)Math.Sin(-s.Angle);
            float dx = s.Cx - s.X, dy = s.Cy - s.Y;
            var local = new NVector2(c * dx - sn * dy, sn * dx + c * dy);
            body.m_Body.SetMass(1f, local, s.Inertia / s.Mass);
        }

        internal static int AttachedColliders(Rigidbody2D body, Collider2D[] results, bool findTriggers)
        {
            int n = 0;
            foreach (Collider2D c in s_Colliders)
            {
                if (c.m_Attached != body || (!findTriggers && c.isTrigger) || !c.isActiveAndEnabled)
                    continue;
                if (results != null && n < results.Length)
                    results[n] = c;
                n++;
            }
            return results != null ? Math.Min(n, results.Length) : n;
        }

        // ---- colliders ----------------------------------------------------------------------------------------------

        internal static void AddCollider(Collider2D collider)
        {
            s_Colliders.Add(collider);
            s_ById[collider.m_InstanceId] = collider;
            Rebuild(collider);
        }

        internal static void RemoveCollider(Collider2D collider)
        {
            DestroyFixtures(collider);
            Rigidbody2D attached = collider.m_Attached;
            collider.m_Attached = null;
            s_Colliders.Remove(collider);
            s_ById.Remove(collider.m_InstanceId);
            if (attached != null)
                MassChanged(attached);
        }

        internal static void ActivationChanged(Behaviour behaviour)
        {
            if (behaviour is Collider2D collider)
                Rebuild(collider);
        }

        internal static void LayerChanged(GameObject go) => RefreshFilters(go);

        internal static void HierarchyChanged(Transform transform)
        {
            foreach (Collider2D c in s_Colliders.ToArray())
            {
                if (c.transform.IsChildOf(transform))
                    Rebuild(c);
            }
        }

        /// <summary>Destroys and recreates the collider's fixtures from its current properties and transforms.</summary>
        internal static void Rebuild(Collider2D collider)
        {
            if (!s_Colliders.Contains(collider))
                return;
            Rigidbody2D previous = collider.m_Attached;
            DestroyFixtures(collider);
            collider.m_Attached = FindBody(collider.transform);
            if (previous != null && previous != collider.m_Attached)
                MassChanged(previous);
            if (!collider.isActiveAndEnabled)
                return;
            s_Shapes.Clear();
            collider.BuildShapes(s_Shapes);
            B2Body host;
            Transform frame;
            if (collider.m_Attached != null)
            {
                host = collider.m_Attached.m_Body;
                frame = collider.m_Attached.transform;
            }
            else
            {
                Transform t = collider.transform;
                Vector3 p = t.position;
                host = World.CreateBody(B2BodyType.Static, new NVector2(p.x, p.y), AngleOf(t), collider.m_InstanceId);
                collider.m_OwnBody = host;
                frame = t;
            }
            collider.m_BuiltMatrix = Relative(collider.transform, frame);
            Native.BodyState state = host.State;
            float cos = (float)Math.Cos(-state.Angle), sin = (float)Math.Sin(-state.Angle);
            var origin = new NVector2(state.X, state.Y);
            NVector2 ToLocal(NVector2 w)
            {
                NVector2 d = w - origin;
                return new NVector2(cos * d.X - sin * d.Y, sin * d.X + cos * d.Y);
            }
            foreach (B2ShapeDef world in s_Shapes)
            {
                B2ShapeDef def = world;
                if (def.Vertices != null)
                {
                    var local = new NVector2[def.Vertices.Length];
                    for (int i = 0; i < local.Length; i++)
                        local[i] = ToLocal(def.Vertices[i]);
                    def.Vertices = local;
                }
                def.Center = ToLocal(def.Center);
                def.IsSensor = collider.isTrigger;
                def.Friction = collider.Friction;
                def.Restitution = collider.Bounciness;
                def.RestitutionThreshold = Physics2D.s_BounceThreshold;
                def.UserId = collider.m_InstanceId;
                LayerMatrix.Filter(collider.gameObject.layer, out def.CategoryBits, out def.MaskBits);
                B2Fixture fixture = host.CreateFixture(def);
                if (fixture.IsNull)
                    continue;
                collider.m_Fixtures.Add(fixture);
                s_ByFixture[fixture.Handle] = collider;
            }
            if (collider.m_Attached != null)
                MassChanged(collider.m_Attached);
        }

        static void DestroyFixtures(Collider2D collider)
        {
            foreach (B2Fixture f in collider.m_Fixtures)
            {
                s_ByFixture.Remove(f.Handle);
                ForgetFixture(f.Handle, collider.m_InstanceId);
                f.Destroy();
            }
            collider.m_Fixtures.Clear();
            if (collider.m_OwnBody.Handle != IntPtr.Zero)
            {
                collider.m_OwnBody.Destroy();
                collider.m_OwnBody = default;
            }
        }

        static Rigidbody2D FindBody(Transform t)
        {
            for (; t != null; t = t.m_Parent)
            {
                Rigidbody2D body = t.gameObject.GetComponent<Rigidbody2D>();
                if (body != null)
                    return body;
            }
            return null;
        }

        // ---- transforms ---------------------------------------------------------------------------------------------

        /// <summary>Moves bodies whose transforms changed since the last sync or step; rebuilds colliders that moved relative to their body.</summary>
        internal static void SyncTransforms()
        {
            if (s_SyncedVersion == SceneGraph.TransformVersion)
                return;
            foreach (Rigidbody2D body in s_Bodies)
            {
                Pose pose = PoseOf(body.transform);
                if (!pose.Equals(body.m_SyncedPose))
                {
                    body.m_Body.SetTransform(new NVector2(pose.X, pose.Y), pose.Angle);
                    body.m_Body.SetAwake(true);
                    body.m_SyncedPose = pose;
                }
            }
            foreach (Collider2D c in s_Colliders.ToArray())
            {
                Transform frame = c.m_Attached != null ? c.m_Attached.transform : c.transform;
                if (!Approximately(Relative(c.transform, frame), c.m_BuiltMatrix))
                {
                    Rebuild(c);
                    continue;
                }
                if (c.m_OwnBody.Handle != IntPtr.Zero)
                {
                    Pose pose = PoseOf(c.transform);
                    Native.BodyState s = c.m_OwnBody.State;
                    if (pose.X != s.X || pose.Y != s.Y || pose.Angle != s.Angle)
                        c.m_OwnBody.SetTransform(new NVector2(pose.X, pose.Y), pose.Angle);
                }
            }
            s_SyncedVersion = SceneGraph.TransformVersion;
        }

        /// <summary>One simulation step: sync, step Box2D, write bodies back to transforms, send the collision messages.</summary>
        internal static bool Simulate(float deltaTime, int simulationLayers)
        {
            if (!(deltaTime > 0f))
                return false;
            SyncTransforms();
            B2World world = World;
            world.SetGravity(new NVector2(Physics2D.gravity.x, Physics2D.gravity.y));
            bool continuous = false;
            foreach (Rigidbody2D body in s_Bodies)
            {
                if (body.bodyType == RigidbodyType2D.Dynamic && body.collisionDetectionMode == CollisionDetectionMode2D.Continuous)
                    continuous = true;
            }
            world.SetContinuous(continuous);
            WarnAboutCompiledConstants(deltaTime);
            FreezeBeforeStep();
            world.Step(deltaTime);
            FreezeAfterStep();
            foreach (Rigidbody2D body in s_Bodies)
            {
                if (body.bodyType == RigidbodyType2D.Static)
                    continue;
                Native.BodyState s = body.m_Body.State;
                Transform t = body.transform;
                Vector3 p = t.position;
                t.position = new Vector3(s.X, s.Y, p.z);
                Vector3 e = t.eulerAngles;
                t.eulerAngles = new Vector3(e.x, e.y, (float)(s.Angle * (180.0 / Math.PI)));
                body.m_SyncedPose = PoseOf(t);
            }
            s_SyncedVersion = SceneGraph.TransformVersion;
            DispatchContacts(world);
            return true;
        }

        static void WarnAboutCompiledConstants(float deltaTime)
        {
            if (s_Warned)
                return;
            bool translation = Math.Abs(Physics2D.maxTranslationSpeed * deltaTime - B2World.MaxTranslationPerStep) > 1e-4f;
            bool offset = Math.Abs(Physics2D.defaultContactOffset - B2ShapeDef.PolygonRadius) > 1e-6f;
            if (!translation && !offset)
                return;
            s_Warned = true;
            LogCapture.Add(LogKind.Warning, $"Twin: Box2D 2.4.1 clamps translation to {B2World.MaxTranslationPerStep} m per step " +
                $"({B2World.MaxTranslationPerStep / deltaTime} m/s at this step) and uses a {B2ShapeDef.PolygonRadius} skin; " +
                $"Physics2D.maxTranslationSpeed = {Physics2D.maxTranslationSpeed}, defaultContactOffset = {Physics2D.defaultContactOffset} are not applied.", null);
        }

        static bool Approximately(Matrix4x4 a, Matrix4x4 b)
        {
            const float k_Tolerance = 1e-5f;
            return Math.Abs(a.m00 - b.m00) < k_Tolerance && Math.Abs(a.m01 - b.m01) < k_Tolerance && Math.Abs(a.m03 - b.m03) < k_Tolerance
                && Math.Abs(a.m10 - b.m10) < k_Tolerance && Math.Abs(a.m11 - b.m11) < k_Tolerance && Math.Abs(a.m13 - b.m13) < k_Tolerance;
        }

        internal struct Pose : IEquatable<Pose>
        {
            public float X, Y, Angle;
            public bool Equals(Pose other) => X == other.X && Y == other.Y && Angle == other.Angle;
        }

        internal static Pose PoseOf(Transform t)
        {
            Vector3 p = t.position;
            return new Pose { X = p.x, Y = p.y, Angle = AngleOf(t) };
        }

        static float AngleOf(Transform t)
        {
            Vector3 right = t.rotation.Rotate(new Vector3(1f, 0f, 0f));
            return (float)Math.Atan2(right.y, right.x);
        }

        // The collider transform's matrix in its frame's space, without the frame's own scale (Box2D bodies are unscaled).
        static Matrix4x4 Relative(Transform collider, Transform frame)
        {
            Pose pose = PoseOf(frame);
            Matrix4x4 unscaled = Matrix4x4.TRS(new Vector3(pose.X, pose.Y, 0f), Quaternion.Euler(0f, 0f, pose.Angle * (float)(180.0 / Math.PI)), Vector3.one);
            Matrix4x4 m = Matrix4x4.Mul(unscaled.AffineInverse, collider.LocalToWorld);
            m.m23 = 0f; // depth does not matter to 2D physics
            return m;
        }
    }
}
