using System.Collections.Generic;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace UnityTwin
{
    /// <summary>
    /// A second loaded scene with its own physics scene (as one created with <c>LocalPhysicsMode.Physics2D</c>), so tests can put
    /// a GameObject somewhere a prediction's physics scene is not: its <c>scene</c> and that scene's <c>GetPhysicsScene2D()</c>
    /// then differ from the loaded scene's. Only which scene an object reports changes: its colliders stay in the twin's one
    /// Box2D world, so tests keep them off the paths they predict. Not a Unity API.
    /// </summary>
    public static class OtherPhysicsScene
    {
        const int k_Handle = 2;

        static readonly HashSet<GameObject> s_Members = new HashSet<GameObject>();

        /// <summary>The other scene's physics scene: valid, and not <c>Physics2D.defaultPhysicsScene</c>.</summary>
        public static PhysicsScene2D Physics => new PhysicsScene2D { m_Handle = k_Handle };

        /// <summary>Makes <paramref name="gameObject"/> report the other scene (its children keep theirs). Undone by <see cref="PlayerLoop.ResetWorld"/>.</summary>
        /// <param name="gameObject">The GameObject to move.</param>
        public static void Place(GameObject gameObject) => s_Members.Add(gameObject);

        // The scene a live GameObject reports.
        internal static Scene SceneOf(GameObject gameObject) =>
            s_Members.Count > 0 && s_Members.Contains(gameObject) ? new Scene { m_Handle = k_Handle } : SceneGraph.ActiveScene;

        internal static bool Owns(Scene scene) => scene.m_Handle == k_Handle;

        internal static void Clear() => s_Members.Clear();
    }
}
