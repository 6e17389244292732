using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Conformance
{
    /// <summary>
    /// Seeded scenes: scene i of seed S always comes out the same (its own <see cref="Random"/> seeded from S and i).
    /// Each flight gets a random body, step 0.005–0.05 s, gravity in any direction, gravityScale 1, 0, negative or large,
    /// damping, and speeds up to beyond Box2D's 2 m-per-step cap. A target surface (chain one- or two-sided, rotated box,
    /// circle, convex polygon) is placed across the free path at a random time, thin two-sided edges often cross the path
    /// before it (a fast small discrete body passes through them), and some scenes hold no target at all.
    /// </summary>
    public static class SceneGenerator
    {
        /// <summary>Generates scene <paramref name="index"/> of <paramref name="seed"/>.</summary>
        public static Scene Make(int seed, int index)
        {
            var r = new Random(unchecked(seed * 1_000_003 + index * 7919 + 17));
            var s = new Scene { Index = index };
            s.Step = (float)Range(r, 0.005, 0.05);
            s.MaxSteps = (int)Math.Ceiling(2.5 / s.Step);
            double angle = r.NextDouble() < 0.6 ? -Math.PI / 2 + Range(r, -0.7, 0.7) : Range(r, 0, 2 * Math.PI);
            double g = Range(r, 3, 25);
            s.Gravity = new Vector2((float)(g * Math.Cos(angle)), (float)(g * Math.Sin(angle)));
            double pick = r.NextDouble();
            s.GravityScale = pick < 0.4 ? 1f : pick < 0.6 ? (float)Range(r, 0.2, 3) : pick < 0.7 ? 0f : pick < 0.82 ? (float)Range(r, -2, -0.2) : (float)Range(r, 4, 10);
            pick = r.NextDouble();
            s.Damping = pick < 0.5 ? 0f : pick < 0.85 ? (float)Range(r, 0, 2) : (float)Range(r, 2, 8);

            s.Body = (BodyKind)r.Next(4);
            s.Radius = (float)Range(r, 0.05, 0.4);
            s.Width = (float)Range(r, 0.1, 1.2);
            s.Height = s.Body == BodyKind.Capsule ? 2f * s.Radius + (float)Range(r, 0.1, 1.0) : (float)Range(r, 0.1, 1.2);
            if (s.Body != BodyKind.Capsule && s.Body != BodyKind.Circle) s.Radius = 0f;
            if (s.Body != BodyKind.Box) s.Width = 0f;
            if (s.Body == BodyKind.Point || s.Body == BodyKind.Circle) s.Height = 0f;

            double cap = 2.0 / s.Step; // Box2D's b2_maxTranslation, 2 m per step
            pick = r.NextDouble();
            double speed = pick < 0.6 ? Range(r, 1, 15) : pick < 0.85 ? Range(r, 15, Math.Min(60, cap)) : Range(r, 0.5 * cap, 1.5 * cap);
            double heading = Range(r, 0, 2 * Math.PI);
            s.Velocity = new Vector2((float)(speed * Math.Cos(heading)), (float)(speed * Math.Sin(heading)));
            s.Position = new Vector2((float)Range(r, -50, 50), (float)Range(r, -50, 50));

            List<(Vector2 P, Vector2 V)> path = FreePath(s);
            float reach = Reach(s);
            if (r.NextDouble() >= 0.08)
                AddTarget(s, r, path, reach);
            int distractors = r.NextDouble() < 0.5 ? r.Next(1, 4) : 0;
            for (int i = 0; i < distractors; i++)
                AddThinEdge(s, r, path, reach);
            return s;
        }

        /// <summary>Half the body's extent plus skins: the launch keeps this much clear of every shape.</summary>
        static float Reach(Scene s) => 0.5f * MathF.Sqrt(s.Width * s.Width + s.Height * s.Height) + s.Radius + 0.05f;

        static double Range(Random r, double lo, double hi) => lo + (hi - lo) * r.NextDouble();

        /// <summary>Box2D's recurrence in double (placement only): the pose and velocity after each step.</summary>
        static List<(Vector2, Vector2)> FreePath(Scene s)
        {
            var list = new List<(Vector2, Vector2)>();
            double h = s.Step, x = s.Position.X, y = s.Position.Y, vx = s.Velocity.X, vy = s.Velocity.Y;
            double gx = s.Gravity.X * s.GravityScale, gy = s.Gravity.Y * s.GravityScale, cap = 2.0 / h;
            list.Add((s.Position, s.Velocity));
            for (int k = 1; k <= s.MaxSteps; k++)
            {
                vx = (vx + h * gx) / (1 + h * s.Damping);
                vy = (vy + h * gy) / (1 + h * s.Damping);
                double v = Math.Sqrt(vx * vx + vy * vy);
                if (v > cap) { vx *= cap / v; vy *= cap / v; }
                x += h * vx;
                y += h * vy;
                list.Add((new Vector2((float)x, (float)y), new Vector2((float)vx, (float)vy)));
            }
            return list;
        }

        /// <summary>A pose on the path far enough from the launch, and the unit normal a surface there faces the body with.</summary>
        static bool Crossing(Scene s, Random r, List<(Vector2 P, Vector2 V)> path, float reach, double from, double to, out Vector2 at, out Vector2 normal)
        {
            at = default;
            normal = default;
            for (int attempt = 0; attempt < 8; attempt++)
            {
                int k = (int)(s.MaxSteps * Range(r, from, to));
                (Vector2 p, Vector2 v) = path[Math.Max(1, Math.Min(k, path.Count - 1))];
                if (Vector2.Distance(p, s.Position) < 3f * reach + 0.5f || v.Length() < 1e-3f)
                    continue;
                double tilt = Range(r, -1.0, 1.0);
                Vector2 back = -Vector2.Normalize(v);
                normal = new Vector2((float)(Math.Cos(tilt) * back.X - Math.Sin(tilt) * back.Y), (float)(Math.Sin(tilt) * back.X + Math.Cos(tilt) * back.Y));
                at = p + (float)Range(r, -0.3, 0.3) * normal;
                return true;
            }
            return false;
        }

        static void AddTarget(Scene s, Random r, List<(Vector2 P, Vector2 V)> path, float reach)
        {
            if (!Crossing(s, r, path, reach, 0.05, 0.6, out Vector2 at, out Vector2 n))
                return;
            var tangent = new Vector2(n.Y, -n.X); // the front (left of this direction) is n
            var g = new GroundShape { Kind = (GroundKind)r.Next(5) };
            switch (g.Kind)
            {
                case GroundKind.TwoSidedChain:
                case GroundKind.OneSidedChain:
                    int count = r.Next(2, 6);
                    double half = Range(r, 0.5, 4);
                    g.Points = new Vector2[count];
                    for (int i = 0; i < count; i++)
                    {
                        double u = -half + 2 * half * i / (count - 1);
                        double bend = count > 2 ? Range(r, -0.25, 0.25) * half / (count - 1) : 0; // gentle, so the front stays the front
                        g.Points[i] = at + (float)u * tangent - (float)(bend * Math.Abs(u) / half) * n;
                    }
                    break;
                case GroundKind.Box:
                    g.Size = new Vector2((float)Range(r, 0.3, 3), (float)Range(r, 0.3, 3));
                    g.AngleDegrees = (float)Range(r, 0, 360);
                    g.Center = at - 0.5f * Math.Min(g.Size.X, g.Size.Y) * n;
                    break;
                case GroundKind.Circle:
                    g.Radius = (float)Range(r, 0.2, 2);
                    g.Center = at - g.Radius * n;
                    break;
                default:
                    int vertices = r.Next(3, 9);
                    double ax = Range(r, 0.3, 2), ay = Range(r, 0.3, 2), spin = Range(r, 0, 2 * Math.PI);
                    var angles = new double[vertices];
                    for (int i = 0; i < vertices; i++) angles[i] = (i + Range(r, -0.3, 0.3)) * 2 * Math.PI / vertices;
                    Vector2 centre = at - (float)Math.Min(ax, ay) * n;
                    g.Points = new Vector2[vertices];
                    for (int i = 0; i < vertices; i++)
                    {
                        double x = ax * Math.Cos(angles[i]), y = ay * Math.Sin(angles[i]);
                        g.Points[i] = centre + new Vector2((float)(x * Math.Cos(spin) - y * Math.Sin(spin)), (float)(x * Math.Sin(spin) + y * Math.Cos(spin)));
                    }
                    break;
            }
            AddIfClear(s, g, reach);
        }

        static void AddThinEdge(Scene s, Random r, List<(Vector2 P, Vector2 V)> path, float reach)
        {
            if (!Crossing(s, r, path, reach, 0.02, 0.4, out Vector2 at, out Vector2 n))
                return;
            var tangent = new Vector2(n.Y, -n.X);
            double half = Range(r, 0.3, 2);
            AddIfClear(s, new GroundShape { Kind = GroundKind.TwoSidedChain, Points = new[] { at - (float)half * tangent, at + (float)half * tangent } }, reach);
        }

        /// <summary>Keeps the shape only when the launch pose stays clear of it by the body's reach (a conservative disc test).</summary>
        static void AddIfClear(Scene s, GroundShape g, float reach)
        {
            var probe = new Scene { Shapes = { g } };
            ReferenceWorld world = BodyMapping.World(probe);
            var caster = new ReferenceCaster(world, ProbeShape.Point);
            if (caster.Cast(new SweepQuery(s.Position, s.Position, reach, true), out _))
                return;
            s.Shapes.Add(g);
        }
    }
}
