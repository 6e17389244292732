using System;

namespace Touchdown.Benchmarks
{
    /// <summary>
    /// Ground truth for Unity's Physics2D (Box2D v2.4): the body's per-step recurrence iterated from scratch in double,
    ///   v ← (v + h·g) · 1/(1 + h·c),  v capped at vmax,  x ← x + h·v,
    /// and the engine's registration rule (<c>Documentation~/how-it-works.md</c>, "When the engine registers the contact")
    /// decided exactly in double on each straight step x_{n−1} → x_n. Written independently of <c>FixedStepIntegrator</c>,
    /// <c>EngineContact</c> and the reference casters.
    /// </summary>
    public static class EngineTruth
    {
        /// <summary>Box2D's b2_linearSlop (world units).</summary>
        const double k_Slop = 0.005;

        /// <summary>
        /// The contact the engine registers. With <paramref name="skin"/> S &gt; 0, for the first steps whose sweep comes
        /// within S: continuous — if the sweep gets within T − 0.25·slop (T = max(slop, S − 3·slop), at most S), registered
        /// in step n at the first point of the sweep at separation T, or where Box2D's time-of-impact solver stops it
        /// although it does not, or stops it on another segment first (<see cref="TruthTerrain.SolverStop(Vector2d, Vector2d, double, double, out double, out int)"/>); otherwise (and in discrete mode) — if x_n lies within
        /// S, registered in step n + 1 at x_n, time n·h; else the step passed within S unseen and the search goes on.
        /// With S = 0: the first step whose sweep touches a surface, at the touch (the path's geometric contact).
        /// </summary>
        /// <param name="terrain">The segments.</param>
        /// <param name="launch">Launch state (its float values are widened exactly).</param>
        /// <param name="step">Physics step h (s), as float like Unity's fixedDeltaTime.</param>
        /// <param name="skin">Contact skin S (world units); 0 gives the path's geometric touch.</param>
        /// <param name="continuous">True for continuous collision detection (the TOI phase), false for discrete.</param>
        /// <param name="maxSpeed">Physics2D.maxTranslationSpeed (world units per second).</param>
        /// <param name="maxSteps">Steps searched (a contact registered in step maxSteps + 1 is outside).</param>
        /// <returns>Time, the body at contact, the surface and the step; <see cref="TruthHit.None"/> if nothing registers.</returns>
        public static TruthHit Land(TruthTerrain terrain, in LaunchState launch, float step, double skin, bool continuous, double maxSpeed, int maxSteps)
        {
            double h = step;
            double gx = (double)launch.Gravity.X * launch.GravityScale, gy = (double)launch.Gravity.Y * launch.GravityScale;
            double damping = 1.0 / (1.0 + h * launch.LinearDamping); // Box2D multiplies by the reciprocal
            double target = Math.Min(skin, Math.Max(k_Slop, skin - 3.0 * k_Slop));
            double tolerance = Math.Min(0.25 * k_Slop, target);
            double x = launch.Position.X, y = launch.Position.Y, vx = launch.Velocity.X, vy = launch.Velocity.Y;
            for (int n = 1; n <= maxSteps; n++)
            {
                vx = (vx + h * gx) * damping;
                vy = (vy + h * gy) * damping;
                double speed = Math.Sqrt(vx * vx + vy * vy);
                if (speed > maxSpeed)
                {
                    vx *= maxSpeed / speed;
                    vy *= maxSpeed / speed;
                }
                double nx = x + h * vx, ny = y + h * vy;
                var a = new Vector2d(x, y);
                var b = new Vector2d(nx, ny);
                if (terrain.FirstSweepHit(a, b, skin, out double s, out int id))
                {
                    if (skin <= 0.0)
                        return new TruthHit((n - 1 + s) * h, x + s * (nx - x), y + s * (ny - y), id, n);
                    if (continuous && terrain.FirstSweepHit(a, b, target - tolerance, out double deep, out int deepId, out int deepSegment))
                    {
                        // The TOI phase takes the earliest stop of all contacts: the solver's axes can stop the body at another
                        // segment's vertex before this one is reached.
                        if (terrain.SolverStop(a, b, target, tolerance, out double passStop, out int passId, out int passSegment)
                            && passSegment != deepSegment && passStop < deep)
                        {
                            return new TruthHit((n - 1 + passStop) * h, x + passStop * (nx - x), y + passStop * (ny - y), passId, n);
                        }
                        // TOI phase of step n: stopped at the first pose of the sweep at separation T (reached before T − tolerance).
                        terrain.FirstSweepHit(a, b, target, out double stop, out _);
                        return new TruthHit((n - 1 + stop) * h, x + stop * (nx - x), y + stop * (ny - y), deepId, n);
                    }
                    if (continuous && terrain.SolverStop(a, b, target, tolerance, out double axisStop, out int axisId))
                    {
                        // TOI phase of step n although the distance stays above T − tolerance: the solver's axes stop it.
                        return new TruthHit((n - 1 + axisStop) * h, x + axisStop * (nx - x), y + axisStop * (ny - y), axisId, n);
                    }
                    // Collide phase of step n + 1 sees the pose x_n.
                    if (n + 1 <= maxSteps && terrain.WithinReach(b, skin, out int poseId))
                        return new TruthHit(n * h, nx, ny, poseId, n + 1);
                }
                x = nx;
                y = ny;
            }
            return TruthHit.None;
        }
    }
}
