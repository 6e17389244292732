namespace UnityEngine
{
    // Scripting Reference: Collider2D.bounds (the members the editor's setup checks use; the rest is in UnityEngine/Collider2D.cs).
    // Twin: the world AABB of the collider's shapes, skins included (Box2D's fixture AABBs), z = the transform's.
    public partial class Collider2D
    {
        public Bounds bounds => UnityTwin.PhysicsQueries.BoundsOf(this);
    }
}
