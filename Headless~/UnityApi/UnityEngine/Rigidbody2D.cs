using System;
using System.Runtime.InteropServices;
using UnityTwin;
using NVector2 = System.Numerics.Vector2;

namespace UnityEngine
{
    // Scripting Reference: Rigidbody2D. linearVelocity/linearDamping exist from 6000.0.11; velocity/drag are obsolete (warning) there.
    // The package reads and writes them only through Runtime/Unity/Rigidbody2DCompat.cs.
    // Twin: one Box2D 2.4.1 body. Mass 1 with the centre of mass of the attached colliders (Unity's defaults: useAutoMass off,
    // mass 1, automatic centre of mass); angular damping 0.05. Setting position or rotation moves the body at once; the
    // Transform follows after the next simulation step.
    public sealed partial class Rigidbody2D : Component
    {
        internal Touchdown.Box2D.B2Body m_Body;
        RigidbodyType2D m_BodyType = RigidbodyType2D.Dynamic;
        float m_GravityScale = 1f;
        float m_LinearDamping;
        float m_AngularDamping = 0.05f;
        bool m_FreezeRotation;

        public Vector2 position
        {
            get { NVector2 p = m_Body.Position; return new Vector2(p.X, p.Y); }
            set { m_Body.SetTransform(new NVector2(value.x, value.y), m_Body.Angle); PhysicsBridge.BodyMoved(this); }
        }
        public float rotation
        {
            get => (float)(m_Body.Angle * (180.0 / Math.PI));
            set { m_Body.SetTransform(m_Body.Position, (float)(value * (Math.PI / 180.0))); PhysicsBridge.BodyMoved(this); }
        }
        public Vector2 worldCenterOfMass { get { NVector2 c = m_Body.WorldCenter; return new Vector2(c.X, c.Y); } }
        public float gravityScale { get => m_GravityScale; set { m_GravityScale = value; ApplyParameters(); } }
        public RigidbodyType2D bodyType
        {
            get => m_BodyType;
            set
            {
                m_BodyType = value;
                m_Body.SetType(ToBox2D(value));
                PhysicsBridge.MassChanged(this);
            }
        }
        public bool freezeRotation { get => m_FreezeRotation; set { m_FreezeRotation = value; ApplyParameters(); } }
        public int attachedColliderCount => PhysicsBridge.AttachedColliders(this, null, true);
        public int GetAttachedColliders([Out] Collider2D[] results) => PhysicsBridge.AttachedColliders(this, results, true);
#if UNITYAPI_6000
        public int GetAttachedColliders([Out] Collider2D[] results, bool findTriggers) => PhysicsBridge.AttachedColliders(this, results, findTriggers);
        public Vector2 linearVelocity { get => LinearVelocity; set => LinearVelocity = value; }
        public float linearDamping { get => m_LinearDamping; set { m_LinearDamping = value; ApplyParameters(); } }
        [Obsolete("Please use Rigidbody2D.linearVelocity instead. (UnityUpgradable) -> linearVelocity", false)]
        public Vector2 velocity { get => LinearVelocity; set => LinearVelocity = value; }
        [Obsolete("Please use Rigidbody2D.linearDamping instead. (UnityUpgradable) -> linearDamping", false)]
        public float drag { get => m_LinearDamping; set { m_LinearDamping = value; ApplyParameters(); } }
#else
        public Vector2 velocity { get => LinearVelocity; set => LinearVelocity = value; }
        public float drag { get => m_LinearDamping; set { m_LinearDamping = value; ApplyParameters(); } }
#endif

        internal UnityTwin.PhysicsBridge.Pose m_SyncedPose;

        internal Vector2 LinearVelocity
        {
            get { NVector2 v = m_Body.LinearVelocity; return new Vector2(v.X, v.Y); }
            set
            {
                if (m_BodyType == RigidbodyType2D.Static)
                    return; // a static body has no velocity (Unity ignores the write)
                m_Body.SetVelocity(new NVector2(value.x, value.y), m_Body.State.W);
                m_Body.SetAwake(true);
            }
        }

        internal float AngularDamping { get => m_AngularDamping; set { m_AngularDamping = value; ApplyParameters(); } }

        internal void ApplyParameters()
        {
            bool bullet = m_CollisionDetectionMode == CollisionDetectionMode2D.Continuous;
            m_Body.SetParameters(m_GravityScale, m_LinearDamping, m_AngularDamping, m_FreezeRotation, bullet);
            m_Body.SetAwake(true);
        }

        internal static Touchdown.Box2D.B2BodyType ToBox2D(RigidbodyType2D type) => type switch
        {
            RigidbodyType2D.Static => Touchdown.Box2D.B2BodyType.Static,
            RigidbodyType2D.Kinematic => Touchdown.Box2D.B2BodyType.Kinematic,
            _ => Touchdown.Box2D.B2BodyType.Dynamic,
        };

        internal override void OnAttached() => PhysicsBridge.AddBody(this);

        internal override void OnDetached() => PhysicsBridge.RemoveBody(this);
    }
}
