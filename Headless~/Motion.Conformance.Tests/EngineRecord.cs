using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Motion.Conformance.Tests
{
    /// <summary>What Box2D did: the body's state after every step and each contact that began with the ground.</summary>
    public sealed class EngineRecord
    {
        /// <summary>Body origin after step i (index 0 = the launch).</summary>
        public readonly List<Vector2> Positions = new List<Vector2>();

        /// <summary>Body velocity after step i (index 0 = the launch).</summary>
        public readonly List<Vector2> Velocities = new List<Vector2>();

        /// <summary>Contacts that began, in order.</summary>
        public readonly List<EngineContact> Contacts = new List<EngineContact>();
    }

    /// <summary>One BeginContact of the body with a terrain fixture.</summary>
    public readonly struct EngineContact
    {
        /// <summary>The 1-based step whose <c>Step</c> call reported it.</summary>
        public readonly int Step;

        /// <summary>Body origin at the callback.</summary>
        public readonly Vector2 CenterOfMass;

        /// <summary>Mean of the manifold's world points.</summary>
        public readonly Vector2 Point;

        /// <summary>Manifold normal, from the terrain toward the body.</summary>
        public readonly Vector2 Normal;

        /// <summary>Creates a record.</summary>
        public EngineContact(int step, Vector2 centerOfMass, Vector2 point, Vector2 normal)
        {
            Step = step;
            CenterOfMass = centerOfMass;
            Point = point;
            Normal = normal;
        }
    }
}
