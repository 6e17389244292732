using System;
using System.Numerics;

namespace Touchdown.Box2D
{
    /// <summary>A <c>b2Body*</c>. Valid until it or its world is destroyed.</summary>
    public readonly struct B2Body : IEquatable<B2Body>
    {
        /// <summary>Wraps a native body.</summary>
        public B2Body(IntPtr handle) => Handle = handle;

        /// <summary>The native <c>b2Body*</c>.</summary>
        public IntPtr Handle { get; }

        /// <summary>The current state: origin, angle, velocities, centre of mass, mass.</summary>
        public Native.BodyState State
        {
            get
            {
                Native.td_body_get(Handle, out Native.BodyState s);
                return s;
            }
        }

        /// <summary>The body origin (m).</summary>
        public Vector2 Position { get { var s = State; return new Vector2(s.X, s.Y); } }
        /// <summary>The body angle (radians).</summary>
        public float Angle => State.Angle;
        /// <summary>The linear velocity of the centre of mass (m/s).</summary>
        public Vector2 LinearVelocity { get { var s = State; return new Vector2(s.Vx, s.Vy); } }
        /// <summary>The world centre of mass (m).</summary>
        public Vector2 WorldCenter { get { var s = State; return new Vector2(s.Cx, s.Cy); } }
        /// <summary>The caller's id.</summary>
        public long UserId => Native.td_body_user(Handle);

        /// <summary>Teleports the body (<c>b2Body::SetTransform</c>).</summary>
        public void SetTransform(Vector2 position, float angle) => Native.td_body_set_transform(Handle, position.X, position.Y, angle);
        /// <summary>Sets linear (m/s) and angular (rad/s) velocity.</summary>
        public void SetVelocity(Vector2 linear, float angular = 0f) => Native.td_body_set_velocity(Handle, linear.X, linear.Y, angular);
        /// <summary>Sets gravity scale, damping, fixed rotation and bullet in one call.</summary>
        public void SetParameters(float gravityScale, float linearDamping, float angularDamping, bool fixedRotation, bool bullet = false) =>
            Native.td_body_set_params(Handle, gravityScale, linearDamping, angularDamping, fixedRotation ? 1 : 0, bullet ? 1 : 0);
        /// <summary>Changes the body type.</summary>
        public void SetType(B2BodyType type) => Native.td_body_set_type(Handle, (int)type);
        /// <summary>Wakes or sleeps the body.</summary>
        public void SetAwake(bool awake) => Native.td_body_set_awake(Handle, awake ? 1 : 0);
        /// <summary>Enables or disables the body (a disabled body takes no part in the simulation).</summary>
        public void SetEnabled(bool enabled) => Native.td_body_set_enabled(Handle, enabled ? 1 : 0);
        /// <summary>Whether the body may sleep.</summary>
        public void SetSleepingAllowed(bool allowed) => Native.td_body_set_sleeping_allowed(Handle, allowed ? 1 : 0);
        /// <summary>Overrides the mass computed from fixture densities.</summary>
        public void SetMass(float mass, Vector2 localCenter, float inertia) => Native.td_body_set_mass(Handle, mass, localCenter.X, localCenter.Y, inertia);
        /// <summary>Recomputes mass from the fixtures.</summary>
        public void ResetMass() => Native.td_body_reset_mass(Handle);

        /// <summary>Adds a fixture; returns a null fixture (<see cref="B2Fixture.IsNull"/>) for a shape Box2D would reject or silently replace (welded or collinear polygon, bad counts).</summary>
        public unsafe B2Fixture CreateFixture(in B2ShapeDef shape)
        {
            int count = shape.Vertices?.Length ?? 0;
            float* xy = stackalloc float[System.Math.Max(2, 2 * count)];
            for (int i = 0; i < count; i++)
            {
                xy[2 * i] = shape.Vertices[i].X;
                xy[2 * i + 1] = shape.Vertices[i].Y;
            }
            var def = new Native.FixtureDef
            {
                Kind = (int)shape.Kind, Count = count, Vertices = count > 0 ? xy : null, Radius = shape.Radius,
                CenterX = shape.Center.X, CenterY = shape.Center.Y, OneSided = shape.OneSided ? 1 : 0,
                Ghost0X = shape.Ghost0.X, Ghost0Y = shape.Ghost0.Y, Ghost3X = shape.Ghost3.X, Ghost3Y = shape.Ghost3.Y,
                Density = shape.Density, Friction = shape.Friction, Restitution = shape.Restitution,
                RestitutionThreshold = shape.RestitutionThreshold, IsSensor = shape.IsSensor ? 1 : 0,
                CategoryBits = shape.CategoryBits, MaskBits = shape.MaskBits, GroupIndex = shape.GroupIndex, UserId = shape.UserId,
            };
            return new B2Fixture(Native.td_fixture_create(Handle, ref def));
        }

        /// <summary>True when a contact between this body and <paramref name="other"/> is touching.</summary>
        public bool IsTouching(B2Body other) => Native.td_body_touching(Handle, other.Handle) != 0;

        /// <summary>Destroys the body and its fixtures.</summary>
        public void Destroy() => Native.td_body_destroy(Handle);

        /// <inheritdoc/>
        public bool Equals(B2Body other) => Handle == other.Handle;
        /// <inheritdoc/>
        public override bool Equals(object obj) => obj is B2Body b && Equals(b);
        /// <inheritdoc/>
        public override int GetHashCode() => Handle.GetHashCode();
    }
}
