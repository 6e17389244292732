using System;
using System.Numerics;

namespace Touchdown.Tests.Casting
{
    /// <summary>One closed-form sweep: a world, a probe, a query and the independently computed first contact.</summary>
    public sealed class SweepCase
    {
        /// <summary>Creates a case named <paramref name="name"/>; <paramref name="build"/> adds the shapes and returns the id of the one to be hit.</summary>
        public SweepCase(
            string name, Func<ReferenceWorld, int> build, ProbeShape probe, Vector2 start, Vector2 end, float inflation,
            double fraction, Vector2 normal, Vector2 point)
        {
            Name = name;
            Build = build;
            Probe = probe;
            Start = start;
            End = end;
            Inflation = inflation;
            Fraction = fraction;
            Normal = normal;
            Point = point;
        }

        /// <summary>World shape and probe kind, e.g. "Box_Capsule".</summary>
        public string Name { get; }

        /// <summary>Adds the world's shapes; returns the surface id expected in the hit.</summary>
        public Func<ReferenceWorld, int> Build { get; }

        /// <summary>The swept body.</summary>
        public ProbeShape Probe { get; }

        /// <summary>Sweep start (world units).</summary>
        public Vector2 Start { get; }

        /// <summary>Sweep end (world units).</summary>
        public Vector2 End { get; }

        /// <summary>Query inflation (world units).</summary>
        public float Inflation { get; }

        /// <summary>Expected contact fraction.</summary>
        public double Fraction { get; }

        /// <summary>Expected unit normal (surface toward probe).</summary>
        public Vector2 Normal { get; }

        /// <summary>Expected contact point on the surface.</summary>
        public Vector2 Point { get; }

        /// <summary>Expected probe centre at contact.</summary>
        public Vector2 CenterOfMass => new Vector2((float)(Start.X + Fraction * (End.X - Start.X)), (float)(Start.Y + Fraction * (End.Y - Start.Y)));
    }
}
