using System;

namespace Touchdown.Box2D
{
    /// <summary>A <c>b2Fixture*</c>. Valid until it, its body or its world is destroyed.</summary>
    public readonly struct B2Fixture : IEquatable<B2Fixture>
    {
        /// <summary>Wraps a native fixture.</summary>
        public B2Fixture(IntPtr handle) => Handle = handle;

        /// <summary>The native <c>b2Fixture*</c>.</summary>
        public IntPtr Handle { get; }
        /// <summary>True for the null fixture that <see cref="B2Body.CreateFixture"/> returns for a rejected shape.</summary>
        public bool IsNull => Handle == IntPtr.Zero;
        /// <summary>The caller's id.</summary>
        public long UserId => Native.td_fixture_user(Handle);
        /// <summary>The body it belongs to.</summary>
        public B2Body Body => new B2Body(Native.td_fixture_body(Handle));
        /// <summary>Children (edges of a chain; 1 otherwise).</summary>
        public int ChildCount => Native.td_fixture_child_count(Handle);

        /// <summary>The distance proxy of child <paramref name="child"/> in body space (<c>b2DistanceProxy::Set</c>).</summary>
        public Native.Proxy Proxy(int child = 0)
        {
            Native.td_fixture_proxy(Handle, child, out Native.Proxy p);
            return p;
        }

        /// <summary>Sensor on or off.</summary>
        public void SetSensor(bool sensor) => Native.td_fixture_set_sensor(Handle, sensor ? 1 : 0);
        /// <summary>Collision filter.</summary>
        public void SetFilter(ushort categoryBits, ushort maskBits, short groupIndex = 0) => Native.td_fixture_set_filter(Handle, categoryBits, maskBits, groupIndex);
        /// <summary>Friction, restitution and restitution threshold (m/s).</summary>
        public void SetMaterial(float friction, float restitution, float restitutionThreshold = 1f) => Native.td_fixture_set_material(Handle, friction, restitution, restitutionThreshold);
        /// <summary>True when a contact between this fixture and <paramref name="other"/> is touching.</summary>
        public bool IsTouching(B2Fixture other) => Native.td_fixture_touching(Handle, other.Handle) != 0;
        /// <summary>Destroys the fixture.</summary>
        public void Destroy() => Native.td_fixture_destroy(Handle);

        /// <inheritdoc/>
        public bool Equals(B2Fixture other) => Handle == other.Handle;
        /// <inheritdoc/>
        public override bool Equals(object obj) => obj is B2Fixture f && Equals(f);
        /// <inheritdoc/>
        public override int GetHashCode() => Handle.GetHashCode();
    }
}
