using System;
using System.Numerics;

namespace Touchdown
{
    public static partial class BounceSolver
    {
        /// <summary>Box2D's <c>b2_linearSlop</c> (world units): contact penetration the solvers leave alone.</summary>
        internal const float k_LinearSlop = 0.005f;

        /// <summary>Box2D's <c>b2_baumgarte</c> (Unity's <c>Physics2D.baumgarteScale</c> default): share of the penetration removed per position iteration.</summary>
        internal const float k_Baumgarte = 0.2f;

        /// <summary>Box2D's <c>b2_toiBaumgarte</c> (Unity's <c>Physics2D.baumgarteTOIScale</c> default): the same in the time-of-impact solve.</summary>
        internal const float k_ToiBaumgarte = 0.75f;

        /// <summary>Box2D's <c>b2_maxLinearCorrection</c> (Unity's <c>Physics2D.maxLinearCorrection</c> default, world units): the largest push per iteration.</summary>
        internal const float k_MaxLinearCorrection = 0.2f;

        /// <summary>Position iterations of a normal step (Unity's <c>Physics2D.positionIterations</c> default) and of the time-of-impact solve (fixed in Box2D).</summary>
        internal const int k_PositionIterations = 3;
        internal const int k_ToiPositionIterations = 20;

        /// <summary>
        /// Separation (world units, negative = inside the contact skin) at which <c>b2TimeOfImpact</c> stops: its target
        /// distance max(slop, R − 3·slop) for the two shapes' total radius R is R − 3·slop for any R ≥ 4·slop (every body
        /// against polygon or edge ground), so 3·slop inside the skin. Its tolerance is slop / 4: a step that ends less than
        /// target − tolerance deep is reported as touching at its end (τ = 1), which <c>SolveTOI</c> skips.
        /// </summary>
        internal const float k_ToiSeparation = -3f * k_LinearSlop;
        internal const float k_ToiTolerance = 0.25f * k_LinearSlop;

        /// <summary>
        /// Fixed-step model: resolves a touch as Box2D 2.4's <c>b2World::Step</c> does. The flight's step n carries the body
        /// from x_{n−1} to x_n with velocity vₙ (gravity of step n already in it); the touch is where that segment enters the
        /// contact skin (separation s = 0), so x_n lies at separation s_n = (n·h − t_touch)·(vₙ·n̂) ≤ 0.
        /// <list type="bullet">
        /// <item><description><b>Time of impact</b> (continuous collision, and s_n deeper than the TOI target by more than its
        /// tolerance): <c>SolveTOI</c> moves the body back to the pose <c>b2TimeOfImpact</c> finds, s ≈ −3·slop (time t_toi,
        /// see <see cref="ToiDelay"/>), pushes it out with the TOI position
        /// solver (up to 20 iterations of Δ = 0.75·(s + slop), stopping once s ≥ −1.5·slop), solves the contact velocity
        /// from vₙ, and integrates the rest of the step, (n·h − t_toi)·v', with the translation cap. Resolved in step n.</description></item>
        /// <item><description><b>Otherwise</b> (discrete collision, or a touch too shallow for the TOI phase): nothing happens in
        /// step n; step n+1 finds the manifold, integrates gravity (and damping), solves the contact velocity from that,
        /// moves x_{n+1} = x_n + h·v', then the position solver pushes out (up to 3 iterations of Δ = 0.2·(s + slop),
        /// stopping after an iteration that began at s ≥ −3·slop). Resolved in step n+1.</description></item>
        /// </list>
        /// Separations are measured along the touch normal from the touch pose, that is against the surface's tangent plane
        /// at the touch: exact on flat surfaces, an approximation where the surface curves within a step.
        /// </summary>
        static BounceContact ResolveFixedStep(in LandingResult touch, in LaunchState flight, in PredictionSettings settings,
            in ContactRules rules, int stepsDone)
        {
            float h = settings.FixedDeltaTime;
            float maxTranslation = h * settings.MaxTranslationSpeed;
            Vector2 n = touch.Normal;
            Vector2 v = touch.ImpactVelocity;
            float vn = Vector2.Dot(v - rules.SurfaceVelocity, n); // separations change at the speed relative to the surface
            float tail = Math.Max(0f, (float)(touch.Step * (double)h - touch.Time)); // touch → end of the touching step
            Vector2 stepEnd = touch.BodyPosition + tail * v;
            float endSeparation = tail * vn;
            double touchTime = stepsDone * (double)h + touch.Time;
            LandingResult shifted = Shift(touch, touchTime, stepsDone + touch.Step);

            bool timeOfImpact = settings.CollisionDetection == CollisionDetection.Continuous && vn < 0f
                && endSeparation < k_ToiSeparation - k_ToiTolerance;
            if (timeOfImpact)
            {
                float toTarget = ToiDelay(tail, h, vn);
                Vector2 pose = touch.BodyPosition + toTarget * v;
                pose = PushOut(pose, n, toTarget * vn, k_ToiBaumgarte, k_ToiPositionIterations, -1.5f * k_LinearSlop);
                Vector2 after = rules.Resolve(v, n, out bool bounced);
                float remainder = tail - toTarget;
                after = CapTranslation(after, remainder, maxTranslation);
                return new BounceContact(shifted, after, stepsDone + touch.Step, pose, pose + remainder * after,
                    rules.Friction, rules.Restitution, bounced, true);
            }

            // Step n+1: the engine's own velocity update (gravity, damping, controller extras), then the contact solve.
            var next = new FixedStepIntegrator(
                new LaunchState(stepEnd, v, flight.Gravity, flight.GravityScale, flight.LinearDamping), settings);
            var none = new NoExtraAcceleration();
            next.Step(ref none);
            Vector2 solved = rules.Resolve(next.Velocity, n, out bool rebounded);
            solved = CapTranslation(solved, h, maxTranslation);
            Vector2 moved = stepEnd + h * solved;
            float separation = endSeparation + h * Vector2.Dot(solved - rules.SurfaceVelocity, n);
            moved = PushOut(moved, n, separation, k_Baumgarte, k_PositionIterations, -3f * k_LinearSlop);
            return new BounceContact(shifted, solved, stepsDone + touch.Step + 1, stepEnd, moved,
                rules.Friction, rules.Restitution, rebounded, false);
        }

        /// <summary>
        /// Seconds from the touch to the pose <c>b2TimeOfImpact</c> reports. Over the step (parameter τ ∈ [0, 1], touch at
        /// τ₀ = 1 − tail/h) the separation s(τ) = (τ − τ₀)·h·vₙ is linear. The root finder alternates bisection and secant
        /// steps and accepts the first iterate within the tolerance of the target: τ = ½ if s(½) is that close, otherwise the
        /// secant's exact root of the linear function. (A step ending within the tolerance of the target gives τ = 1, which
        /// <c>SolveTOI</c> ignores: the caller only comes here when the step ends deeper.)
        /// </summary>
        static float ToiDelay(float tail, float h, float vn)
        {
            float start = 1f - tail / h;
            float half = (0.5f - start) * h * vn;
            if (start < 0.5f && Math.Abs(half - k_ToiSeparation) < k_ToiTolerance)
                return (0.5f - start) * h;
            return Math.Min(tail, k_ToiSeparation / vn);
        }

        /// <summary>
        /// Box2D's position solver for one contact point against an immovable surface: each iteration moves the body along
        /// the normal by −clamp(β·(s + slop), −maxCorrection, 0) and stops after an iteration that began with s ≥ <paramref name="good"/>.
        /// </summary>
        static Vector2 PushOut(Vector2 position, Vector2 normal, float separation, float baumgarte, int iterations, float good)
        {
            for (int i = 0; i < iterations; i++)
            {
                float before = separation;
                float correction = Math.Max(-k_MaxLinearCorrection, Math.Min(0f, baumgarte * (separation + k_LinearSlop)));
                position -= correction * normal;
                separation -= correction;
                if (before >= good)
                    break;
            }
            return position;
        }

        /// <summary>Box2D's translation cap: a velocity that would move more than <paramref name="maxTranslation"/> in <paramref name="duration"/> is scaled down (and stays so).</summary>
        static Vector2 CapTranslation(Vector2 velocity, float duration, float maxTranslation)
        {
            float travel = duration * velocity.Length();
            return travel > maxTranslation ? velocity * (maxTranslation / travel) : velocity;
        }
    }
}
