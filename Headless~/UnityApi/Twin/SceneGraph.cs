using System.Collections.Generic;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace UnityTwin
{
    /// <summary>
    /// The twin's one loaded scene: its GameObjects, its MonoBehaviours in execution order and the destroys due at the end of the
    /// frame. Not Unity API: the package cannot reach it (namespace UnityTwin), tests and the loop can.
    /// </summary>
    public static class SceneGraph
    {
        static readonly List<GameObject> s_Objects = new List<GameObject>();
        static readonly List<Object> s_PendingDestroy = new List<Object>();
        static int s_TransformVersion;

        internal static readonly Scene ActiveScene = new Scene { m_Handle = 1 };

        /// <summary>
        /// When true, the loaded scene's physics scene reports invalid, as a Unity scene whose physics scene was destroyed does:
        /// <c>Scene.GetPhysicsScene2D()</c> then throws. Reset by <see cref="PlayerLoop.ResetWorld"/>.
        /// </summary>
        public static bool PhysicsSceneInvalid { get; set; }

        /// <summary>Every live GameObject, in creation order.</summary>
        public static IReadOnlyList<GameObject> Objects => s_Objects;

        /// <summary>Bumped whenever any transform changes; the physics bridge compares it to know whether to sync.</summary>
        internal static int TransformVersion => s_TransformVersion;

        internal static void Register(GameObject go) => s_Objects.Add(go);

        internal static void Unregister(GameObject go) => s_Objects.Remove(go);

        internal static void TransformsChanged() => s_TransformVersion++;

        internal static void ParentChanged(Transform transform) => PhysicsBridge.HierarchyChanged(transform);

        internal static PhysicsScene2D PhysicsSceneOf(Scene scene)
        {
            if (OtherPhysicsScene.Owns(scene))
                return OtherPhysicsScene.Physics;
            return scene.m_Handle == ActiveScene.m_Handle && !PhysicsSceneInvalid ? Physics2D.defaultPhysicsScene : default;
        }

        internal static void ScheduleDestroy(Object obj)
        {
            if (!s_PendingDestroy.Contains(obj))
                s_PendingDestroy.Add(obj);
        }

        internal static void FlushDestroys()
        {
            for (int i = 0; i < s_PendingDestroy.Count; i++)
                Object.DestroyImmediate(s_PendingDestroy[i]);
            s_PendingDestroy.Clear();
        }

        /// <summary>Destroys every GameObject immediately (between tests).</summary>
        internal static void Clear()
        {
            OtherPhysicsScene.Clear();
            s_PendingDestroy.Clear();
            for (int i = s_Objects.Count - 1; i >= 0; i--)
            {
                if (i < s_Objects.Count && s_Objects[i].transform.m_Parent == null)
                    Object.DestroyImmediate(s_Objects[i]);
            }
            s_Objects.Clear();
            PhysicsSceneInvalid = false;
        }
    }
}
