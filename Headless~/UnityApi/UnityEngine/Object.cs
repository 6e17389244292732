using UnityTwin;

namespace UnityEngine
{
    // Scripting Reference: Object (UnityEngine.CoreModule). Unity overloads == so a destroyed object compares equal to null.
    // Twin: Destroy takes effect at the end of the frame (UnityTwin.PlayerLoop), DestroyImmediate at once.
    public partial class Object
    {
        static int s_NextInstanceId;
        string m_Name = "";
        internal readonly int m_InstanceId = ++s_NextInstanceId;
        internal bool m_Destroyed;

        public string name { get => m_Name; set => m_Name = value ?? ""; }
        public static void Destroy(Object obj)
        {
            if (!IsAlive(obj))
                return;
            SceneGraph.ScheduleDestroy(obj);
        }
        public static void DestroyImmediate(Object obj)
        {
            if (!IsAlive(obj))
                return;
            obj.DestroyNow();
        }
        public static implicit operator bool(Object exists) => IsAlive(exists);
        public static bool operator ==(Object x, Object y)
        {
            bool xNull = !IsAlive(x), yNull = !IsAlive(y);
            if (xNull || yNull)
                return xNull && yNull;
            return ReferenceEquals(x, y);
        }
        public static bool operator !=(Object x, Object y) => !(x == y);
        public override bool Equals(object other) => other is Object o ? this == o : other == null && !IsAlive(this);
        public override int GetHashCode() => m_InstanceId;

        internal static bool IsAlive(Object obj) => !ReferenceEquals(obj, null) && !obj.m_Destroyed;

        // Subclasses detach themselves (components from their GameObject, GameObjects with their children) and send OnDestroy.
        internal virtual void DestroyNow() => m_Destroyed = true;
    }
}
