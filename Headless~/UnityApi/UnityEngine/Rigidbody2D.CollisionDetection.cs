namespace UnityEngine
{
    // Scripting Reference: Rigidbody2D.collisionDetectionMode (every version 2022.3-6000.x; default Discrete).
    // Twin: Continuous makes the Box2D body a bullet, and Box2D's world-wide continuous physics (TOI) runs while any dynamic body
    // is Continuous; with every body Discrete it is off, so only collisions at the new positions are found (stock Box2D 2.4.1
    // cannot switch TOI per body: in a world mixing both modes the Discrete bodies also get TOI against static bodies).
    public sealed partial class Rigidbody2D
    {
        CollisionDetectionMode2D m_CollisionDetectionMode = CollisionDetectionMode2D.Discrete;

        public CollisionDetectionMode2D collisionDetectionMode
        {
            get => m_CollisionDetectionMode;
            set
            {
                m_CollisionDetectionMode = value;
                ApplyParameters();
            }
        }
    }
}
