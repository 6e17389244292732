namespace UnityEngine
{
    // Scripting Reference: PhysicsMaterial2D (defaults: friction 0.4, bounciness 0).
    public sealed partial class PhysicsMaterial2D : Object
    {
        public PhysicsMaterial2D() { }
        public PhysicsMaterial2D(string name) { this.name = name; }
        public float friction { get; set; } = 0.4f;
        public float bounciness { get; set; }
    }
}
