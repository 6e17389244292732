using System;
using System.Collections.Generic;
using System.Numerics;
using Touchdown.Box2D;

namespace Touchdown.Conformance
{
    /// <summary>
    /// The truth: the scene's body in a Box2D 2.4.1 world (continuous physics on or off = Unity's Continuous/Discrete),
    /// stepped until BeginContact. A second body with the same motion that collides with nothing (mask bits 0) gives the
    /// free pose at the end of each step, for <c>b2TimeOfImpact</c> over the contact step's sweep. Sleeping is off, as a
    /// flying body never sleeps in these scenes' time spans in Unity either (sleep needs 0.5 s below 0.01 m/s).
    /// </summary>
    public static class Box2DTruth
    {
        const long k_BodyId = -1;

        /// <summary>Runs the scene in Box2D.</summary>
        public static Truth Run(Scene s, bool continuous)
        {
            using var world = new B2World(s.Gravity);
            world.SetContinuous(continuous);
            world.SetAllowSleeping(false);
            B2Body ground = world.CreateBody(B2BodyType.Static, Vector2.Zero);
            var groundFixtures = new List<B2Fixture>[s.Shapes.Count];
            for (int i = 0; i < s.Shapes.Count; i++)
            {
                groundFixtures[i] = new List<B2Fixture>();
                foreach (B2ShapeDef def in BodyMapping.GroundFixtures(s.Shapes[i]))
                {
                    B2ShapeDef d = def;
                    d.UserId = i + 1;
                    B2Fixture f = ground.CreateFixture(d);
                    if (f.IsNull) throw new InvalidOperationException("Box2D rejected shape " + (i + 1) + " of " + s.Describe());
                    groundFixtures[i].Add(f);
                }
            }

            B2Body body = Launch(world, s, false);
            B2Body ghost = Launch(world, s, true);
            B2ShapeDef[] bodyShapes = BodyMapping.BodyFixtures(s);
            var truth = new Truth();
            for (int k = 1; k <= s.MaxSteps; k++)
            {
                Vector2 before = body.Position;
                world.Step(s.Step);
                foreach (Native.ContactEvent e in world.Events)
                {
                    if (e.Begin == 0) continue;
                    bool aIsBody = e.UserA == k_BodyId;
                    long other = aIsBody ? e.UserB : e.UserA;
                    if ((!aIsBody && e.UserB != k_BodyId) || other < 1) continue;
                    truth.Landed = true;
                    truth.Step = k;
                    truth.SurfaceId = (int)other;
                    truth.CenterOfMass = aIsBody ? new Vector2(e.Ax, e.Ay) : new Vector2(e.Bx, e.By);
                    truth.InToi = truth.CenterOfMass != before;
                    truth.PointCount = e.PointCount;
                    truth.Point0 = new Vector2(e.P0x, e.P0y);
                    truth.Point1 = new Vector2(e.P1x, e.P1y);
                    truth.Time = truth.InToi
                        ? (k - 1 + ImpactFraction(bodyShapes, before, ghost.Position, groundFixtures[other - 1])) * (double)s.Step
                        : (k - 1) * (double)s.Step;
                    return truth;
                }
            }
            return truth;
        }

        static B2Body Launch(B2World world, Scene s, bool ghost)
        {
            B2Body b = world.CreateBody(B2BodyType.Dynamic, s.Position);
            foreach (B2ShapeDef def in BodyMapping.BodyFixtures(s))
            {
                B2ShapeDef d = def;
                d.UserId = ghost ? -2 : k_BodyId;
                if (ghost)
                {
                    d.CategoryBits = 0;
                    d.MaskBits = 0;
                }
                b.CreateFixture(d);
            }
            b.SetParameters(s.GravityScale, s.Damping, 0f, true);
            b.SetSleepingAllowed(false);
            b.SetVelocity(s.Velocity);
            return b;
        }

        /// <summary>Earliest <c>b2TimeOfImpact</c> fraction of the body's free sweep start → end against the shape's children; NaN if none.</summary>
        static double ImpactFraction(B2ShapeDef[] bodyShapes, Vector2 start, Vector2 end, List<B2Fixture> fixtures)
        {
            double best = double.NaN;
            Native.Sweep still = B2Geometry.Sweep(Vector2.Zero, Vector2.Zero, Vector2.Zero);
            Native.Sweep moving = B2Geometry.Sweep(Vector2.Zero, start, end);
            foreach (B2ShapeDef shape in bodyShapes)
            {
                Native.Proxy proxy = BodyProxy(shape);
                foreach (B2Fixture f in fixtures)
                {
                    for (int child = 0; child < f.ChildCount; child++)
                    {
                        B2Geometry.ToiState state = B2Geometry.TimeOfImpact(f.Proxy(child), still, proxy, moving, 1f, out float t);
                        if (state == B2Geometry.ToiState.Touching && !(t >= best)) best = t;
                    }
                }
            }
            return best;
        }

        static Native.Proxy BodyProxy(B2ShapeDef shape)
        {
            if (shape.Kind == B2ShapeKind.Circle)
                return B2Geometry.MakeProxy(new[] { shape.Center }, shape.Radius);
            return B2Geometry.MakeProxy(shape.Vertices, shape.Radius);
        }
    }
}
