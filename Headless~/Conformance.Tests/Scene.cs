using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using System.Text;

namespace Touchdown.Conformance
{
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
