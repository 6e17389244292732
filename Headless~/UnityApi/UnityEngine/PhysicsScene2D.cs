using UnityTwin;

namespace UnityEngine
{
    // Scripting Reference: PhysicsScene2D. Note the argument order: distance comes BEFORE the filter and the results array.
    // Twin: handle 1 is the default physics scene (the only one); default(PhysicsScene2D) is invalid and finds nothing.
    // Results are sorted by distance; a full array keeps the nearest hits.
    public partial struct PhysicsScene2D
    {
        internal int m_Handle;

        public bool IsValid() => m_Handle != 0;
        public int Raycast(Vector2 origin, Vector2 direction, float distance, ContactFilter2D contactFilter, RaycastHit2D[] results) =>
            IsValid() ? PhysicsQueries.Raycast(origin, direction, distance, contactFilter, results) : 0;
        public int Raycast(Vector2 origin, Vector2 direction, float distance, RaycastHit2D[] results, int layerMask = Physics2D.DefaultRaycastLayers) =>
            Raycast(origin, direction, distance, Legacy(layerMask), results);
        public int CircleCast(Vector2 origin, float radius, Vector2 direction, float distance, ContactFilter2D contactFilter, RaycastHit2D[] results) =>
            IsValid() ? PhysicsQueries.Cast(CastProxy.Circle(origin, radius), direction, distance, contactFilter, results) : 0;
        public int CircleCast(Vector2 origin, float radius, Vector2 direction, float distance, RaycastHit2D[] results, int layerMask = Physics2D.DefaultRaycastLayers) =>
            CircleCast(origin, radius, direction, distance, Legacy(layerMask), results);
        public int BoxCast(Vector2 origin, Vector2 size, float angle, Vector2 direction, float distance, ContactFilter2D contactFilter, RaycastHit2D[] results) =>
            IsValid() ? PhysicsQueries.Cast(CastProxy.Box(origin, size, angle), direction, distance, contactFilter, results) : 0;
        public int BoxCast(Vector2 origin, Vector2 size, float angle, Vector2 direction, float distance, RaycastHit2D[] results, int layerMask = Physics2D.DefaultRaycastLayers) =>
            BoxCast(origin, size, angle, direction, distance, Legacy(layerMask), results);
        public int CapsuleCast(Vector2 origin, Vector2 size, CapsuleDirection2D capsuleDirection, float angle, Vector2 direction, float distance, ContactFilter2D contactFilter, RaycastHit2D[] results) =>
            IsValid() ? PhysicsQueries.Cast(CastProxy.Capsule(origin, size, capsuleDirection, angle), direction, distance, contactFilter, results) : 0;
        public int CapsuleCast(Vector2 origin, Vector2 size, CapsuleDirection2D capsuleDirection, float angle, Vector2 direction, float distance, RaycastHit2D[] results, int layerMask = Physics2D.DefaultRaycastLayers) =>
            CapsuleCast(origin, size, capsuleDirection, angle, direction, distance, Legacy(layerMask), results);

        public int OverlapPoint(Vector2 point, ContactFilter2D contactFilter, Collider2D[] results) =>
            IsValid() ? PhysicsQueries.Overlap(CastProxy.Circle(point, 0f), contactFilter, results) : 0;
        public int OverlapCircle(Vector2 point, float radius, ContactFilter2D contactFilter, Collider2D[] results) =>
            IsValid() ? PhysicsQueries.Overlap(CastProxy.Circle(point, radius), contactFilter, results) : 0;
        public int OverlapBox(Vector2 point, Vector2 size, float angle, ContactFilter2D contactFilter, Collider2D[] results) =>
            IsValid() ? PhysicsQueries.Overlap(CastProxy.Box(point, size, angle), contactFilter, results) : 0;
        public int OverlapCapsule(Vector2 point, Vector2 size, CapsuleDirection2D direction, float angle, ContactFilter2D contactFilter, Collider2D[] results) =>
            IsValid() ? PhysicsQueries.Overlap(CastProxy.Capsule(point, size, direction, angle), contactFilter, results) : 0;

        static ContactFilter2D Legacy(int layerMask) => ContactFilter2D.CreateLegacyFilter(layerMask, float.NegativeInfinity, float.PositiveInfinity);

        internal bool Simulate(float deltaTime, int simulationLayers = Physics2D.AllLayers)
        {
            if (!IsValid() || Physics2D.simulationMode != SimulationMode2D.Script)
                return false; // Unity simulates from script only in SimulationMode2D.Script
            return PhysicsBridge.Simulate(deltaTime, simulationLayers);
        }
    }
}
