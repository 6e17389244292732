using System;
using System.Numerics;

namespace Touchdown.Tests
{
    /// <summary>
    /// Independent ground truth in double precision: closed forms and a from-scratch iteration of Box2D's recurrence.
    /// Nothing here calls the package's solver, integrator or trajectory code.
    /// </summary>
    public static class Reference
    {
        /// <summary>Smallest root t &gt; <paramref name="after"/> of a·t² + b·t + c = 0, or NaN.</summary>
        public static double FirstRoot(double a, double b, double c, double after = 1e-12)
        {
            if (Math.Abs(a) < 1e-15)
            {
                if (Math.Abs(b) < 1e-15) return double.NaN;
                double t = -c / b;
                return t > after ? t : double.NaN;
            }
            double disc = b * b - 4 * a * c;
            if (disc < 0) return double.NaN;
            double sq = Math.Sqrt(disc);
            double t1 = (-b - sq) / (2 * a), t2 = (-b + sq) / (2 * a);
            double lo = Math.Min(t1, t2), hi = Math.Max(t1, t2);
            if (lo > after) return lo;
            if (hi > after) return hi;
            return double.NaN;
        }

        /// <summary>
        /// First time the parabola p0 + v0·t + g·t²/2 meets the line through <paramref name="linePoint"/> with normal
        /// <paramref name="lineNormal"/> (n·x = n·q), solved as a quadratic.
        /// </summary>
        public static double ParabolaMeetsLine(Vector2 p0, Vector2 v0, Vector2 g, Vector2 linePoint, Vector2 lineNormal, double after = 1e-12)
        {
            double nx = lineNormal.X, ny = lineNormal.Y;
            double a = 0.5 * (nx * g.X + ny * g.Y);
            double b = nx * v0.X + ny * v0.Y;
            double c = nx * (p0.X - linePoint.X) + ny * (p0.Y - linePoint.Y);
            return FirstRoot(a, b, c, after);
        }

        /// <summary>The paper's equations (3)–(4) in double: x0 + vx·t, y0 + vy·t + g·t²/2 (vector gravity).</summary>
        public static (double X, double Y) Parabola(Vector2 p0, Vector2 v0, Vector2 g, double t) =>
            (p0.X + v0.X * t + 0.5 * g.X * t * t, p0.Y + v0.Y * t + 0.5 * g.Y * t * t);

        /// <summary>
        /// The paper's method against a horizontal line y = <paramref name="groundY"/> in double: the first chord i that
        /// crosses it and t = ((i−1) + f)·Δt with f the chord fraction.
        /// </summary>
        public static (int Step, double Time) PaperOnFlatGround(Vector2 p0, Vector2 v0, Vector2 g, double dt, double groundY, int maxSteps)
        {
            var prev = Parabola(p0, v0, g, 0);
            for (int i = 1; i <= maxSteps; i++)
            {
                var cur = Parabola(p0, v0, g, i * dt);
                if (prev.Y > groundY && cur.Y <= groundY)
                {
                    double f = (prev.Y - groundY) / (prev.Y - cur.Y);
                    return (i, (i - 1 + f) * dt);
                }
                prev = cur;
            }
            return (0, double.NaN);
        }

        /// <summary>Box2D's <c>b2_linearSlop</c> (m), the unit of its contact tolerances.</summary>
        public const double LinearSlop = 0.005;

        /// <summary>
        /// When Box2D registers a body that moves from height <paramref name="y"/> to <paramref name="next"/> above flat
        /// ground during step <paramref name="n"/> (continuous collision), written from Box2D 2.4's step order: the TOI
        /// phase of step n when the step ends below T − tolerance, T = max(slop, skin − 3·slop) and tolerance = slop/4
        /// (both capped by the skin), the body stopped at height T; otherwise the collide phase of step n + 1 when the step
        /// ends within the skin, at the height it ended. <paramref name="fraction"/> is where along the step the body is then.
        /// Discrete collision (<paramref name="continuous"/> false) has no TOI phase: only the collide phase registers.
        /// </summary>
        public static bool Box2DRegisters(int n, double y, double next, double skin, out int step, out double fraction, out double height,
            bool continuous = true)
        {
            double target = Math.Min(skin, Math.Max(LinearSlop, skin - 3 * LinearSlop));
            double tolerance = Math.Min(LinearSlop / 4, target);
            step = 0;
            fraction = height = double.NaN;
            if (continuous && next <= target - tolerance)
            {
                step = n;
                fraction = Math.Max(0, (y - target) / (y - next));
                height = target;
                return true;
            }
            if (next <= skin)
            {
                step = n + 1;
                fraction = 1;
                height = next;
                return true;
            }
            return false;
        }

        /// <summary>
        /// Box2D v2.4's recurrence for a free body, from scratch in double: per step v = (v + h·a)/(1 + h·c), speed capped,
        /// x += h·v, until <see cref="Box2DRegisters"/> says the engine registers the contact with the ground y =
        /// <paramref name="groundY"/> (in the mode <paramref name="continuous"/> says). Returns that step, the time and place
        /// of the body then, and its velocity in the step that reached the ground.
        /// </summary>
        public static (int Step, double Time, double X, double VY, double Y) Box2DOnFlatGround(
            Vector2 p0, Vector2 v0, Vector2 g, double h, double damping, double skin, double groundY, int maxSteps,
            double maxSpeed = double.PositiveInfinity, bool continuous = true)
        {
            double x = p0.X, y = p0.Y, vx = v0.X, vy = v0.Y;
            for (int n = 1; n <= maxSteps; n++)
            {
                vx = (vx + h * g.X) / (1 + h * damping);
                vy = (vy + h * g.Y) / (1 + h * damping);
                double speed = Math.Sqrt(vx * vx + vy * vy);
                if (speed > maxSpeed) { vx *= maxSpeed / speed; vy *= maxSpeed / speed; }
                double nx = x + h * vx, ny = y + h * vy;
                if (Box2DRegisters(n, y - groundY, ny - groundY, skin, out int step, out double f, out double height, continuous))
                    return (step, (n - 1 + f) * h, x + f * (nx - x), vy, groundY + height);
                x = nx; y = ny;
            }
            return (0, double.NaN, double.NaN, double.NaN, double.NaN);
        }

        /// <summary>Rotates <paramref name="v"/> by <paramref name="degrees"/> counter-clockwise.</summary>
        public static Vector2 Rotate(Vector2 v, double degrees)
        {
            double r = degrees * Math.PI / 180, c = Math.Cos(r), s = Math.Sin(r);
            return new Vector2((float)(c * v.X - s * v.Y), (float)(s * v.X + c * v.Y));
        }
    }
}
