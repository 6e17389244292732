namespace UnityTwin
{
    /// <summary>
    /// Test-only counters of the twin's physics calls, so tests can show how many queries package code makes: every
    /// PhysicsScene2D/Physics2D query (ray, shape cast, overlap, closest point) and every <c>Physics2D.SyncTransforms</c>.
    /// Not a Unity API; reset them at the start of what you measure.
    /// </summary>
    public static class PhysicsCallCounter
    {
        /// <summary>Physics queries run since the last <see cref="Reset"/>.</summary>
        public static int Queries { get; internal set; }

        /// <summary>Of <see cref="Queries"/>, the casts: rays and shape casts (not overlaps nor closest points).</summary>
        public static int Casts { get; internal set; }

        /// <summary><c>Physics2D.SyncTransforms</c> calls since the last <see cref="Reset"/>.</summary>
        public static int SyncTransforms { get; internal set; }

        /// <summary>Sets every counter to 0.</summary>
        public static void Reset()
        {
            Queries = 0;
            Casts = 0;
            SyncTransforms = 0;
        }
    }
}
