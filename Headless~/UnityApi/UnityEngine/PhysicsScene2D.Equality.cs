using System;

namespace UnityEngine
{
    // Scripting Reference: PhysicsScene2D equality. As Unity: two values are the same physics scene when their handles match.
    public partial struct PhysicsScene2D : IEquatable<PhysicsScene2D>
    {
        public static bool operator ==(PhysicsScene2D lhs, PhysicsScene2D rhs) => lhs.m_Handle == rhs.m_Handle;

        public static bool operator !=(PhysicsScene2D lhs, PhysicsScene2D rhs) => lhs.m_Handle != rhs.m_Handle;

        public override int GetHashCode() => m_Handle;

        public override bool Equals(object other) => other is PhysicsScene2D scene && scene.m_Handle == m_Handle;

        public bool Equals(PhysicsScene2D other) => m_Handle == other.m_Handle;
    }
}
