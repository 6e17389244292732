using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using System.Text;

namespace Touchdown.Conformance
{
    /// <summary>The body shapes the core sweeps, each with its Box2D counterpart (see <see cref="BodyMapping"/>).</summary>
    public enum BodyKind
    {
        /// <summary>A point probe; in Box2D a circle of radius 0.01 (a point with a polygon's skin).</summary>
        Point,
        /// <summary>A circle of <see cref="Scene.Radius"/>.</summary>
        Circle,
        /// <summary>A vertical capsule of width 2·<see cref="Scene.Radius"/> and height <see cref="Scene.Height"/>.</summary>
        Capsule,
        /// <summary>An axis-aligned box of <see cref="Scene.Width"/> × <see cref="Scene.Height"/>.</summary>
        Box,
    }

    /// <summary>The static shapes a scene holds.</summary>
    public enum GroundKind
    {
        /// <summary>An open polyline blocking from both sides.</summary>
        TwoSidedChain,
        /// <summary>An open polyline blocking from its front only.</summary>
        OneSidedChain,
        /// <summary>A rotated box.</summary>
        Box,
        /// <summary>A circle.</summary>
        Circle,
        /// <summary>A convex polygon of 3 to 8 vertices.</summary>
        Polygon,
    }

    /// <summary>One static shape in Box2D's terms: polygon and edge vertices are the cores (skin 0.01 around), a circle its full radius.</summary>
    public sealed class GroundShape
    {
        /// <summary>What it is.</summary>
        public GroundKind Kind;
        /// <summary>Chain points (a one-sided chain faces the left of this order), polygon vertices, or a box's centre.</summary>
        public Vector2[] Points;
        /// <summary>Box full size.</summary>
        public Vector2 Size;
        /// <summary>Box angle (degrees).</summary>
        public float AngleDegrees;
        /// <summary>Circle centre.</summary>
        public Vector2 Center;
        /// <summary>Circle radius in Box2D.</summary>
        public float Radius;
    }

    /// <summary>One generated flight: the body, its launch, the step and the static shapes.</summary>
    public sealed class Scene
    {
        /// <summary>Index within the run (with the run's seed it regenerates the scene).</summary>
        public int Index;
        /// <summary>The body's shape.</summary>
        public BodyKind Body;
        /// <summary>Circle radius, capsule half width (Box2D sizes).</summary>
        public float Radius;
        /// <summary>Box width.</summary>
        public float Width;
        /// <summary>Box or capsule height.</summary>
        public float Height;
        /// <summary>Launch position of the centre.</summary>
        public Vector2 Position;
        /// <summary>Launch velocity.</summary>
        public Vector2 Velocity;
        /// <summary>World gravity.</summary>
        public Vector2 Gravity;
        /// <summary>Rigidbody2D.gravityScale.</summary>
        public float GravityScale;
        /// <summary>Linear damping.</summary>
        public float Damping;
        /// <summary>Fixed step h (s).</summary>
        public float Step;
        /// <summary>Steps simulated at most.</summary>
        public int MaxSteps;
        /// <summary>Static shapes; surface id = index + 1.</summary>
        public readonly List<GroundShape> Shapes = new List<GroundShape>();

        /// <summary>Everything needed to rebuild the scene by hand, on one line per shape.</summary>
        public string Describe()
        {
            var b = new StringBuilder();
            b.Append("scene ").Append(Index).Append(": body ").Append(Body)
                .Append(" r ").Append(F(Radius)).Append(" w ").Append(F(Width)).Append(" h ").Append(F(Height))
                .Append(" | launch ").Append(V(Position)).Append(" v ").Append(V(Velocity))
                .Append(" | gravity ").Append(V(Gravity)).Append(" scale ").Append(F(GravityScale))
                .Append(" damping ").Append(F(Damping)).Append(" | step ").Append(F(Step)).Append(" maxSteps ").Append(MaxSteps);
            for (int i = 0; i < Shapes.Count; i++)
            {
                GroundShape s = Shapes[i];
                b.Append("\n    shape ").Append(i + 1).Append(' ').Append(s.Kind);
                if (s.Kind == GroundKind.Circle)
                    b.Append(" centre ").Append(V(s.Center)).Append(" r ").Append(F(s.Radius));
                else if (s.Kind == GroundKind.Box)
                    b.Append(" centre ").Append(V(s.Center)).Append(" size ").Append(V(s.Size)).Append(" angle ").Append(F(s.AngleDegrees));
                else
                    foreach (Vector2 p in s.Points) b.Append(' ').Append(V(p));
            }
            return b.ToString();
        }

        static string F(float v) => v.ToString("R", CultureInfo.InvariantCulture);
        static string V(Vector2 v) => "(" + F(v.X) + ", " + F(v.Y) + ")";
    }
}
