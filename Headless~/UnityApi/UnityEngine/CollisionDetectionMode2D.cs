namespace UnityEngine
{
    // Scripting Reference: CollisionDetectionMode2D (UnityEngine.Physics2DModule). The obsolete alias None (= Discrete) is not declared.
    public enum CollisionDetectionMode2D
    {
        Discrete = 0,
        Continuous = 1,
    }
}
