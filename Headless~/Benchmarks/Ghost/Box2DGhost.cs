using System.Diagnostics;
using Touchdown.Box2D;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// Ghost simulation on the real engine, as Unity users predict with <c>PhysicsScene2D.Simulate</c>: a dynamic circle body
    /// (fixed rotation, gravity scale 1, no damping) is put into the level's Box2D world at the launch state and the world is
    /// stepped at 50 Hz (8 velocity and 3 position iterations, continuous physics on) until Box2D calls <c>BeginContact</c>
    /// for it. Only the stepping is timed: creating and destroying the body, which a ghost scene would also pay, is not.
    /// </summary>
    public static class Box2DGhost
    {
        /// <summary>Runs one flight.</summary>
        /// <param name="level">The level (its world must hold no other dynamic body).</param>
        /// <param name="flight">The flight.</param>
        /// <param name="h">Step (s).</param>
        /// <param name="maxSteps">Steps after which the flight counts as not landed.</param>
        /// <param name="ticks">Stopwatch ticks spent stepping.</param>
        /// <returns>The 1-based step whose <c>BeginContact</c> named the body, or 0 when none did.</returns>
        public static int Land(Box2DLevel level, in GhostFlight flight, float h, int maxSteps, out long ticks)
        {
            B2World world = level.World;
            B2Body body = world.CreateBody(B2BodyType.Dynamic, flight.Launch.Position);
            body.SetParameters(flight.Launch.GravityScale, flight.Launch.LinearDamping, 0f, true);
            B2Fixture fixture = body.CreateFixture(B2ShapeDef.Circle(System.Numerics.Vector2.Zero, flight.Radius));
            body.SetVelocity(flight.Launch.Velocity);
            int landed = 0;
            long begin = Stopwatch.GetTimestamp();
            for (int n = 1; n <= maxSteps && landed == 0; n++)
            {
                world.Step(h);
                foreach (Native.ContactEvent e in world.Events)
                {
                    if (e.Begin != 0 && (e.FixtureA == fixture.Handle || e.FixtureB == fixture.Handle))
                    {
                        landed = n;
                        break;
                    }
                }
            }
            ticks = Stopwatch.GetTimestamp() - begin;
            body.Destroy();
            return landed;
        }
    }
}
