using System;

namespace UnityEngine
{
    // Scripting Reference: Physics2D (global settings and stepping used by the package and its PlayMode tests).
    // Twin defaults as Unity's: gravity (0, −9.81), maxTranslationSpeed 100, defaultContactOffset 0.01, queriesStartInColliders
    // and queriesHitTriggers true, autoSyncTransforms false, simulationMode FixedUpdate. Box2D 2.4.1 compiles its contact skin
    // (b2_polygonRadius 0.01) and its translation clamp (b2_maxTranslation 2 m per step, = 100 m/s at 0.02 s) in: the twin keeps
    // these two settings for reading, and logs a warning when a simulation step would need other values.
    public partial class Physics2D
    {
        public const int IgnoreRaycastLayer = 1 << 2;
        public const int DefaultRaycastLayers = ~IgnoreRaycastLayer;
        public const int AllLayers = ~0;
        internal static Vector2 s_Gravity = new Vector2(0f, -9.81f);
        internal static float s_MaxTranslationSpeed = 100f;
        internal static float s_DefaultContactOffset = 0.01f;
        internal static bool s_QueriesStartInColliders = true;
        internal static bool s_QueriesHitTriggers = true;
        internal static bool s_AutoSyncTransforms;
        internal static SimulationMode2D s_SimulationMode = SimulationMode2D.FixedUpdate;

        public static Vector2 gravity { get => s_Gravity; set => s_Gravity = value; }
        public static float maxTranslationSpeed { get => s_MaxTranslationSpeed; set => s_MaxTranslationSpeed = value; }
        public static float defaultContactOffset { get => s_DefaultContactOffset; set => s_DefaultContactOffset = Math.Max(0.0001f, value); }
        public static bool queriesStartInColliders { get => s_QueriesStartInColliders; set => s_QueriesStartInColliders = value; }
        public static bool queriesHitTriggers { get => s_QueriesHitTriggers; set => s_QueriesHitTriggers = value; }
#if UNITYAPI_6000
        [Obsolete("(stub) Physics2D.autoSyncTransforms is obsolete from Unity 6000.3; call Physics2D.SyncTransforms where needed.", false)]
#endif
        public static bool autoSyncTransforms { get => s_AutoSyncTransforms; set => s_AutoSyncTransforms = value; }
        public static SimulationMode2D simulationMode { get => s_SimulationMode; set => s_SimulationMode = value; }
        public static PhysicsScene2D defaultPhysicsScene => new PhysicsScene2D { m_Handle = 1 };
        public static void SyncTransforms()
        {
            UnityTwin.PhysicsCallCounter.SyncTransforms++;
            UnityTwin.PhysicsBridge.SyncTransforms();
        }
#if UNITYAPI_6000
        public static bool Simulate(float deltaTime) => defaultPhysicsScene.Simulate(deltaTime);
        public static bool Simulate(float deltaTime, int simulationLayers = AllLayers) => defaultPhysicsScene.Simulate(deltaTime, simulationLayers);
#else
        public static bool Simulate(float step) => defaultPhysicsScene.Simulate(step);
#endif
    }
}
