namespace Touchdown.Box2D
{
    /// <summary>Box2D's body types (<c>b2BodyType</c>).</summary>
    public enum B2BodyType
    {
        /// <summary>Zero velocity, infinite mass.</summary>
        Static = 0,
        /// <summary>Moved by its velocity only; no gravity, no forces.</summary>
        Kinematic = 1,
        /// <summary>Moved by gravity, forces and contacts.</summary>
        Dynamic = 2,
    }
}
