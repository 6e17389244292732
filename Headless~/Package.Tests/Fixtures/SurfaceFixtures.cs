using System.Numerics;

namespace Touchdown.PackageTests.SurfaceFixtures
{
    /// <summary>A public type with a public nested type, for the exported-type count.</summary>
    public static class Outer
    {
        /// <summary>Counted as a type of its own.</summary>
        public sealed class Nested
        {
        }
    }

    /// <summary>Extensions the Unity-extension check must find (on UnityEngine types) and must not (on System.Numerics).</summary>
    public static class VectorExtensions
    {
        /// <summary>By value.</summary>
        public static UnityEngine.Vector2 Flip(this UnityEngine.Vector2 v) => new UnityEngine.Vector2(v.y, v.x);

        /// <summary>By reference.</summary>
        public static void Nudge(this ref UnityEngine.Vector2 v) => v.x += 1f;

        /// <summary>On a class.</summary>
        public static void Stop(this UnityEngine.Rigidbody2D body) { }

        /// <summary>Not a Unity type.</summary>
        public static Vector2 Flip(this Vector2 v) => new Vector2(v.Y, v.X);
    }
}
