using System;
using System.Numerics;

namespace Touchdown.Tests
{
    /// <summary>
    /// Reference geometry for the planner tests: a ground chain with steps and a slope, floating boxes, a tilted polygon, a
    /// boulder and a ceiling slab, plus an independent double-precision replay of the fixed-step recurrence for constraints.
    /// </summary>
    public static class PlanningLevel
    {
        /// <summary>Gravity of every case.</summary>
        public static readonly Vector2 Gravity = new Vector2(0f, -9.81f);

        static ReferenceWorld s_World;

        /// <summary>The level, built once (casts on a built world never allocate).</summary>
        public static ReferenceWorld World
        {
            get
            {
                if (s_World != null)
                    return s_World;
                var world = new ReferenceWorld();
                world.AddEdgeChain(new[]
                {
                    new Vector2(-40f, 0f), new Vector2(-12f, 0f), new Vector2(-12f, 1f), new Vector2(-4f, 1f),
                    new Vector2(4f, -1f), new Vector2(14f, -1f), new Vector2(14f, 2f), new Vector2(40f, 2f),
                });
                world.AddBox(new Vector2(-7f, 5f), new Vector2(4f, 0.5f), 0f);
                world.AddBox(new Vector2(8f, 4f), new Vector2(3f, 0.6f), 10f);
                world.AddPolygon(new[] { new Vector2(18f, 5f), new Vector2(24f, 6f), new Vector2(23f, 7f), new Vector2(18f, 6f) });
                world.AddCircle(new Vector2(0f, 1.5f), 1f);
                world.AddBox(new Vector2(-20f, 9f), new Vector2(10f, 0.5f), 0f);
                world.BuildIndex();
                s_World = world;
                return world;
            }
        }

        /// <summary>A random probe: a point, circle, box or capsule of character size.</summary>
        public static ProbeShape Probe(Random random)
        {
            switch (random.Next(4))
            {
                case 0: return ProbeShape.Point;
                case 1: return ProbeShape.Circle(0.2f + 0.3f * (float)random.NextDouble());
                case 2: return ProbeShape.Box(new Vector2(0.4f + 0.4f * (float)random.NextDouble(), 0.6f + 0.8f * (float)random.NextDouble()));
                default: return ProbeShape.Capsule(new Vector2(0.4f + 0.3f * (float)random.NextDouble(), 0.8f + 0.8f * (float)random.NextDouble()));
            }
        }

        /// <summary>A launch point in open air above the ground, clear of the probe's extent.</summary>
        public static Vector2 Launch(Random random)
        {
            float x = -36f + 72f * (float)random.NextDouble();
            float ground = x < -12f ? 0f : x < -4f ? 1f : x < 4f ? 1f - (x + 4f) / 4f : x < 14f ? -1f : 2f;
            return new Vector2(x, ground + 1.2f + 0.5f * (float)random.NextDouble());
        }

        /// <summary>
        /// The highest step position above the launch, by Box2D's recurrence in double from scratch (gravity with rise/fall
        /// multipliers, Padé damping, terminal speed, speed cap, x += h·v), until the body moves down.
        /// </summary>
        public static double Apex(Vector2 velocity, in PredictionSettings s, in LaunchState launch)
        {
            double h = s.FixedDeltaTime, c = launch.LinearDamping, g = -launch.Gravity.Y * launch.GravityScale;
            double vx = velocity.X, vy = velocity.Y, y = 0, top = 0;
            for (int n = 0; n < s.MaxSteps; n++)
            {
                double a = -g * (vy > 0 ? s.RiseGravityMultiplier : s.FallGravityMultiplier);
                vx /= 1 + h * c;
                vy = (vy + h * a) / (1 + h * c);
                if (s.TerminalSpeed > 0f && -vy > s.TerminalSpeed) vy = -s.TerminalSpeed; // 0 = no cap
                double speed = Math.Sqrt(vx * vx + vy * vy);
                if (speed > s.MaxTranslationSpeed) { vx *= s.MaxTranslationSpeed / speed; vy *= s.MaxTranslationSpeed / speed; }
                y += h * vy;
                top = Math.Max(top, y);
                if (vy <= 0) return top;
            }
            return double.PositiveInfinity;
        }
    }
}
