using System;

namespace UnityEngine
{
    // Scripting Reference: PhysicsSceneExtensions2D. As Unity: an invalid Unity scene throws ArgumentException, a valid scene whose
    // physics scene is invalid throws Exception; it never returns an invalid PhysicsScene2D.
    public static partial class PhysicsSceneExtensions2D
    {
        public static PhysicsScene2D GetPhysicsScene2D(this SceneManagement.Scene scene)
        {
            if (!scene.IsValid())
                throw new ArgumentException("Cannot get physics scene; Unity scene is invalid.", nameof(scene));
            PhysicsScene2D physicsScene = UnityTwin.SceneGraph.PhysicsSceneOf(scene);
            if (physicsScene.IsValid())
                return physicsScene;
            throw new Exception("The physics scene associated with the Unity scene is invalid.");
        }
    }
}
