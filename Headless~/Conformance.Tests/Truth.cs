using System.Numerics;

namespace Touchdown.Conformance
{
    /// <summary>Where Box2D's own body began its first contact.</summary>
    public struct Truth
    {
        /// <summary>A BeginContact with a static shape happened within the scene's steps.</summary>
        public bool Landed;
        /// <summary>The 1-based <c>b2World::Step</c> call during which BeginContact fired.</summary>
        public int Step;
        /// <summary>True when it fired in the TOI phase (the body had moved within the step), false in the collide phase.</summary>
        public bool InToi;
        /// <summary>Surface id of the shape touched.</summary>
        public int SurfaceId;
        /// <summary>
        /// Seconds from the start: TOI phase (k − 1 + t)·h with t from <c>b2TimeOfImpact</c> over the step's free sweep;
        /// collide phase (k − 1)·h, the pose the manifold was computed at. NaN when b2TimeOfImpact found no impact.
        /// </summary>
        public double Time;
        /// <summary>The body origin when BeginContact fired.</summary>
        public Vector2 CenterOfMass;
        /// <summary>World manifold points (1 or 2).</summary>
        public Vector2 Point0, Point1;
        /// <summary>Manifold point count.</summary>
        public int PointCount;
    }
}
