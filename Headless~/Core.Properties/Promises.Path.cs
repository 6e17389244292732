using System;
using System.Numerics;

namespace Touchdown.Properties
{
    /// <summary>The promises about the searched path and the contact (see the main part of <see cref="Promises"/>).</summary>
    public static partial class Promises
    {
        static void Contact(Query q, in LandingResult r, ReadOnlySpan<Vector2> path, int count, int steps, float step, int surfaceCount)
        {
            bool inside = r.Status == LandingStatus.StartedInside;
            Ensure(DocumentedRules.Finite(r.Time) && (inside ? r.Time == 0f : r.Time > 0f), "Time finite, > 0 (0 only for StartedInside)", r);
            Ensure(r.Time <= (double)steps * step * (1 + 1e-6), "Time ≤ EffectiveSteps·step", r);
            Ensure(r.Step >= 1 && r.Step <= steps && (!inside || r.Step == 1), "Step in [1, EffectiveSteps] (1 for StartedInside)", r);
            double slack = 2e-6 * r.Time + 1e-7;
            Ensure(r.Time >= (r.Step - 1) * (double)step - slack && r.Time <= r.Step * (double)step + slack, "Time lies within its step's interval", r);
            Ensure(DocumentedRules.Finite(r.Point) && DocumentedRules.Finite(r.CenterOfMass) && DocumentedRules.Finite(r.Normal)
                && DocumentedRules.Finite(r.ImpactVelocity), "Point, CenterOfMass, Normal, ImpactVelocity finite", r);
            Ensure(Math.Abs(r.Normal.Length() - 1f) <= 1e-3f, "Normal has unit length", r);
            Ensure(r.SurfaceId >= 1 && r.SurfaceId <= surfaceCount, "SurfaceId names a shape of the world", r);

            Vector2 up = UpOf(q.Launch);
            double angle = Math.Acos(Math.Max(-1.0, Math.Min(1.0, Vector2.Dot(r.Normal, up) / (double)r.Normal.Length()))) * 180 / Math.PI;
            Ensure(r.SurfaceAngle >= 0f && r.SurfaceAngle <= 180f && Math.Abs(r.SurfaceAngle - angle) <= 0.1, "SurfaceAngle is the angle of Normal from up", r, angle);
            Ensure(r.Surface == DocumentedRules.Classify(r.SurfaceAngle, q.Settings.MaxGroundAngle), "Surface follows the documented ground/wall/ceiling bands", r);

            Ensure(count == r.Step + 1, "the path holds the launch, Step − 1 positions and the body position", r);
            Ensure(ResultBits.Same(path[count - 1], r.CenterOfMass), "the path ends exactly at CenterOfMass", r);
            Vector2 previous = path[count - 2];
            if (q.Settings.Model == MotionModel.FixedStep)
            {
                // The body moves in a straight line during a step, with the step's velocity: x_i = x_{i−1} + h·v_i.
                Vector2 move = step * r.ImpactVelocity;
                double fraction = r.Time / (double)step - (r.Step - 1);
                Vector2 expected = previous + (float)fraction * move;
                double tolerance = 4e-6 * (Magnitude(previous) + move.Length()) + move.Length() * 4 * Ulp(r.Time) / step + 1e-6;
                Ensure(Vector2.Distance(expected, r.CenterOfMass) <= tolerance,
                    "CenterOfMass lies on the step segment from the previous path point, at the time's fraction (detail: off by, allowed)",
                    r, Vector2.Distance(expected, r.CenterOfMass), tolerance);
                // Exact sweeps accept only normals opposing the motion (SweepQuery's contract). Checked for the package's
                // reference caster only: the test-only SegmentTestWorld cannot resolve normals of discs far below its double
                // precision at the scene's scale (a contact offset of 1e-17 around coordinates of 0.1). The segment swept is
                // rebuilt with the integrator's float operation x + h·v: near the float resolution of x it can differ from h·v
                // in direction, or vanish. The reference caster treats sweeps shorter than about 1e-6 world units as no motion
                // (it then reports any surface it touches), so only longer sweeps are checked.
                // A contact the engine registers at a pose (the collide phase of the next step) may be with a surface the
                // body moves away from or along: Box2D's manifold does not look at the motion. Only sweep contacts are checked.
                Vector2 swept = (previous + move) - previous;
                bool atPose = r.Step >= 2 && ResultBits.Same(previous, r.CenterOfMass);
                if (q.Caster == CasterChoice.Reference && swept.Length() > 1e-5f && !atPose)
                    Ensure(Vector2.Dot(r.Normal, swept) <= 1e-4f * swept.Length(), "Normal opposes the swept motion (reference caster)", r);
            }
            else
            {
                // The body lies on a chord of the curve; a chord over time T strays at most a·T²/8 from the curve at the same time.
                var curve = new ControllerCurve(q.Launch, q.Settings);
                if (curve.IllConditioned)
                    return;
                curve.At(r.Time, out Vector2 onCurve, out Vector2 velocity);
                double tolerance = curve.MaxAcceleration * step * (double)step / 8 * 1.01 + 2e-6 * curve.Scale(r.Time) + 1e-5;
                Ensure(Vector2.Distance(onCurve, r.CenterOfMass) <= tolerance,
                    "CenterOfMass lies within a·Δt²/8 of the curve at Time (detail: off by, allowed)", r, Vector2.Distance(onCurve, r.CenterOfMass), tolerance);
                double velocityTolerance = 4e-6 * (curve.Speed + curve.MaxAcceleration * r.Time) + curve.MaxAcceleration * 4 * Ulp(r.Time) + 1e-5;
                Ensure(Vector2.Distance(velocity, r.ImpactVelocity) <= velocityTolerance,
                    "ImpactVelocity is the curve's velocity at Time (detail: off by, allowed)", r, Vector2.Distance(velocity, r.ImpactVelocity), velocityTolerance);
            }
        }

        /// <summary>Fixed-step path: every step moves at most h·maxTranslationSpeed, and at most h·terminal along gravity.</summary>
        static void FixedStepPath(Query q, ReadOnlySpan<Vector2> path, int count, in LandingResult r)
        {
            float h = q.Settings.FixedDeltaTime;
            Vector2 down = SceneGen.DownOf(q.Launch);
            Vector2 g = q.Launch.Gravity * q.Launch.GravityScale;
            double pull = g.Length() * Math.Max(q.Settings.RiseGravityMultiplier, q.Settings.FallGravityMultiplier)
                + (q.UseHook ? q.HookAcceleration.Length() : 0.0);
            bool gravity = q.Launch.Gravity.X * q.Launch.GravityScale != 0f || q.Launch.Gravity.Y * q.Launch.GravityScale != 0f;
            for (int i = 1; i < count; i++)
            {
                Vector2 move = path[i] - path[i - 1];
                double rounding = 4 * Ulp(Math.Max(Magnitude(path[i]), Magnitude(path[i - 1])));
                Ensure(move.Length() <= h * (double)q.Settings.MaxTranslationSpeed * (1 + 1e-5) + rounding,
                    "every path step moves at most h·MaxTranslationSpeed (detail: index)", r, i);
                // The clamp v − (along − terminal)·down rounds relative to the speed before it, which is at most the previous
                // step's speed plus h·(gravity + hook).
                double before = (i == 1 ? q.Launch.Velocity.Length() : (path[i - 1] - path[i - 2]).Length() / h) + h * pull;
                if (gravity && q.Settings.TerminalSpeed > 0f && !float.IsPositiveInfinity(q.Settings.TerminalSpeed))
                    Ensure(Vector2.Dot(move, down) <= h * (double)q.Settings.TerminalSpeed * (1 + 1e-5) + rounding + 4e-7 * h * before + 1e-6 * move.Length(),
                        "every path step falls at most h·TerminalSpeed (detail: index)", r, i);
            }
        }

        /// <summary>
        /// The block search promises the result of casting every segment, one by one. For the paper model (which casts
        /// chords exactly, no refinement) every path segment before the contact's own is cast exactly here, through a fresh
        /// caster: each must miss. For the fixed-step model the engine's registration rule (how-it-works.md) must not have
        /// fired earlier: no earlier step's sweep gets within the TOI decision distance T − tolerance of a surface (continuous
        /// mode; T = max(slop, skin − 3·slop), tolerance slop/4, both capped by the skin), and no earlier step ends within the
        /// skin. A hit here means a conservative cast missed what an exact one finds, in the solver's span bounds or in the
        /// caster's conservative mode.
        /// </summary>
        static void BruteForce(Query q, QueryRunner runner, ReadOnlySpan<Vector2> path, int points, in LandingResult r)
        {
            if (q.Settings.Model != MotionModel.FixedStep)
            {
                for (int i = 1; i < points; i++)
                {
                    if (runner.Cast(new SweepQuery(path[i - 1], path[i], 0f, false), out CastHit hit))
                        Ensure(false, "no segment before the reported one is hit when cast on its own (detail: segment, fraction)", r, i, hit.Fraction);
                }
                return;
            }

            float skin = q.Settings.ContactOffset;
            const float slop = 0.005f; // Box2D's b2_linearSlop
            float target = Math.Min(skin, Math.Max(slop, skin - 3f * slop));
            float decision = target - Math.Min(slop / 4f, target);
            bool continuous = q.Settings.CollisionDetection == CollisionDetection.Continuous;
            // The last point searched is exempt when the contact was registered there (the next step's collide phase) or
            // when nothing was found (its registration would fall in the step after the window). So are the first poses while
            // the body is still within the skin of what it started touching: the surface it leaves is not a landing.
            bool contact = r.Status == LandingStatus.Landed || r.Status == LandingStatus.StartedInside;
            bool lastExempt = !contact || (r.Step >= 2 && ResultBits.Same(path[points - 1], r.CenterOfMass));
            bool leaving = runner.Cast(new SweepQuery(path[0], path[0], skin, false), out _);
            for (int i = 1; i < points; i++)
            {
                // The rule applies where the step's exact skin sweep hits (the body approaches a surface): a body gliding
                // within the skin of a surface without approaching it is not looked for (how-it-works.md).
                if (!runner.Cast(new SweepQuery(path[i - 1], path[i], skin, false), out _))
                {
                    leaving = false;
                    continue;
                }
                if (continuous && runner.Cast(new SweepQuery(path[i - 1], path[i], decision, false), out CastHit toi))
                    Ensure(false, "no step before the reported one gets within the TOI decision distance (detail: segment, fraction)", r, i, toi.Fraction);
                bool within = (i < points - 1 || !lastExempt) && runner.Cast(new SweepQuery(path[i], path[i], skin, false), out _);
                leaving &= within;
                if (within && !leaving)
                    Ensure(false, "no step before the reported one ends within the skin (detail: step)", r, i);
            }
        }

        /// <summary>Analytic and paper paths: sample k lies on the independent curve at k·Δt.</summary>
        static void CurvePath(Query q, ReadOnlySpan<Vector2> path, int samples, in LandingResult r)
        {
            var curve = new ControllerCurve(q.Launch, q.Settings);
            if (curve.IllConditioned)
                return;
            double dt = q.Settings.TimeStep;
            for (int k = 0; k < samples; k++)
            {
                curve.At(k * dt, out Vector2 expected, out _);
                double tolerance = 2e-6 * curve.Scale(k * dt) + 1e-5;
                Ensure(Vector2.Distance(expected, path[k]) <= tolerance,
                    "every path sample lies on the curve at k·Δt (detail: k, off by, allowed)", r, k, Vector2.Distance(expected, path[k]), tolerance);
            }
        }
    }
}
