using System;

namespace Touchdown.Cli.Tests
{
    /// <summary>The expected answers, computed here in double precision without the core.</summary>
    internal static class Kinematics
    {
        public struct Contact
        {
            public int Step;
            public double Time, X, Y, Vx, Vy;
            /// <summary>Clearance of the body from the surface when the contact is registered.</summary>
            public double Gap;
        }

        /// <summary>
        /// Box2D v2.4's step as Unity runs it: v ← (v + h·g) / (1 + h·damping), the translation capped at maxSpeed·h (scaling v),
        /// then x ← x + h·v. The contact is registered as Box2D's step order does with continuous collision (the CLI default):
        /// in step n when the move x(n−1) → x(n) gets below the time-of-impact target T = max(slop, skin − 3·slop) by more than
        /// its tolerance slop/4 (slop 0.005; both capped by the skin), the body then at clearance T; otherwise in step n + 1,
        /// at x(n), when x(n) lies within the skin.
        /// </summary>
        public static Contact FixedStep(Flight f)
        {
            double h = f.FixedDeltaTime, skin = f.ContactOffset;
            const double slop = 0.005;
            double target = Math.Min(skin, Math.Max(slop, skin - 3 * slop)), decision = target - Math.Min(slop / 4, target);
            double x = f.X0, y = f.Y0, vx = f.Vx, vy = f.Vy;
            double before = f.Clearance(x, y);
            for (int n = 1; n <= 100000; n++)
            {
                vx = (vx + h * f.Gx) / (1 + h * f.Damping);
                vy = (vy + h * f.Gy) / (1 + h * f.Damping);
                double speed = Math.Sqrt(vx * vx + vy * vy);
                if (speed > f.MaxSpeed)
                {
                    vx *= f.MaxSpeed / speed;
                    vy *= f.MaxSpeed / speed;
                }
                double nx = x + h * vx, ny = y + h * vy, after = f.Clearance(nx, ny);
                if (before > skin && after <= decision)
                {
                    double t = (before - target) / (before - after);
                    return new Contact { Step = n, Time = (n - 1 + t) * h, X = x + t * (nx - x), Y = y + t * (ny - y), Vx = vx, Vy = vy, Gap = target };
                }
                if (before > skin && after <= skin)
                    return new Contact { Step = n + 1, Time = n * h, X = nx, Y = ny, Vx = vx, Vy = vy, Gap = after };
                x = nx;
                y = ny;
                before = after;
            }
            throw new InvalidOperationException("the scene never lands: " + f.Name);
        }

        /// <summary>
        /// The exact parabola p(t) = p0 + v0·t + g·t²/2 against the line: clearance(t) = a·t² + b·t + c0 = 0 with
        /// a = n·g/2, b = n·v0, c0 = clearance(p0); the answer is the earliest root where the body approaches (derivative below 0).
        /// </summary>
        public static Contact Parabola(Flight f)
        {
            double a = (f.Nx * f.Gx + f.Ny * f.Gy) / 2, b = f.Nx * f.Vx + f.Ny * f.Vy, c0 = f.Clearance(f.X0, f.Y0);
            double best = double.PositiveInfinity;
            if (Math.Abs(a) < 1e-12)
                best = -c0 / b;
            else
            {
                double root = Math.Sqrt(b * b - 4 * a * c0);
                foreach (double t in new[] { (-b - root) / (2 * a), (-b + root) / (2 * a) })
                    if (t > 0 && 2 * a * t + b < 0 && t < best) best = t;
            }
            double T = best;
            return new Contact
            {
                Step = (int)Math.Ceiling(T / f.TimeStep),
                Time = T,
                X = f.X0 + f.Vx * T + f.Gx * T * T / 2,
                Y = f.Y0 + f.Vy * T + f.Gy * T * T / 2,
                Vx = f.Vx + f.Gx * T,
                Vy = f.Vy + f.Gy * T,
            };
        }

        /// <summary>The paper's method: samples at t = i·Δt on the parabola, the first chord reaching the line, t = ((i−1) + d_hit/d_segment)·Δt.</summary>
        public static Contact Paper(Flight f)
        {
            double dt = f.TimeStep, before = f.Clearance(f.X0, f.Y0), px = f.X0, py = f.Y0;
            for (int i = 1; i <= 100000; i++)
            {
                double t = i * dt;
                double x = f.X0 + f.Vx * t + f.Gx * t * t / 2, y = f.Y0 + f.Vy * t + f.Gy * t * t / 2;
                double after = f.Clearance(x, y);
                if (before > 0 && after <= 0)
                {
                    double u = before / (before - after);
                    return new Contact { Step = i, Time = (i - 1 + u) * dt, X = px + u * (x - px), Y = py + u * (y - py) };
                }
                px = x;
                py = y;
                before = after;
            }
            throw new InvalidOperationException("the scene never lands: " + f.Name);
        }
    }
}
