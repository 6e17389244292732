using System;
using System.Numerics;

namespace Touchdown
{
    internal static partial class BounceSolver
    {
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
        /// Fixed-step model: resolves a touch as Box2D 2.4's <c>b2World::Step</c> does, in the step and at the pose where
        /// <see cref="LandingSolver"/> reports the engine registering it (<see cref="EngineContact"/>: one rule for both).
        /// Step n of the flight carries the body from x_{n−1} to x_n with velocity vₙ (gravity of step n already in it).
        /// Separations s are measured from the contact skin S (s &lt; 0 inside it) along the touch normal.
        /// <list type="bullet">
        /// <item><description><b>Time of impact</b> (registered in the TOI phase of step n, the body stopped inside the step
        /// where it is T from the surface, s = T − S): <c>SolveTOI</c> pushes it out with the TOI position solver (up to 20
        /// iterations of Δ = 0.75·(s + slop), stopping once an iteration began at s ≥ −1.5·slop), solves the contact velocity
        /// from vₙ, and integrates the rest of the step, (n·h − t_toi)·v', with the translation cap. Resolved in step n.</description></item>
        /// <item><description><b>Collide phase</b> (registered in step n + 1 at x_n, which ended step n within the skin): step
        /// n + 1 integrates gravity (and damping), solves the contact velocity from that, moves x_{n+1} = x_n + h·v', then the
        /// position solver pushes out (up to 3 iterations of Δ = 0.2·(s + slop), stopping after an iteration that began at
        /// s ≥ −3·slop), from the separation of x_n measured by one cast (<see cref="EngineContact.SkinSeparation"/>).
        /// Resolved in step n + 1.</description></item>
        /// </list>
        /// The push-out moves along the touch normal, against the surface's tangent plane at the touch: exact on flat
        /// surfaces, an approximation where the surface curves within a step.
        /// </summary>
        static BounceContact ResolveFixedStep<TCaster>(in LandingResult touch, in LaunchState flight, in PredictionSettings settings,
            in ContactRules rules, int stepsDone, ref TCaster caster, ref int casts)
            where TCaster : ISegmentCaster
        {
            float h = settings.FixedDeltaTime;
            float skin = settings.ContactOffset;
            float maxTranslation = h * settings.MaxTranslationSpeed;
            Vector2 n = touch.Normal;
            Vector2 v = touch.ImpactVelocity;
            int step = stepsDone + touch.Step;
            LandingResult shifted = Shift(touch, stepsDone * (double)h + touch.Time, step);

            if (touch.TimeOfImpact)
            {
                Vector2 pose = PushOut(touch.CenterOfMass, n, EngineContact.ToiSeparation(skin) - skin,
                    k_ToiBaumgarte, k_ToiPositionIterations, -1.5f * EngineContact.k_LinearSlop);
                Vector2 after = rules.Resolve(v, n, out bool bounced);
                float remainder = Math.Max(0f, (float)(touch.Step * (double)h - touch.Time)); // TOI → end of step n
                after = CapTranslation(after, remainder, maxTranslation);
                return new BounceContact(shifted, after, step, pose, pose + remainder * after,
                    rules.Friction, rules.Restitution, bounced, true);
            }

            // Step n + 1 from x_n: the engine's own velocity update (gravity, damping, controller extras), then the contact solve.
            // x_{n−1} lay outside the skin (else an earlier step registered), so x_n is at most one step's relative travel inside it.
            float reach = 2f * skin + h * (v - rules.SurfaceVelocity).Length();
            float separation = EngineContact.SkinSeparation(ref caster, touch.CenterOfMass, n, skin, reach, touch.Time, ref casts);
            var next = new FixedStepIntegrator(
                new LaunchState(touch.CenterOfMass, v, flight.Gravity, flight.GravityScale, flight.LinearDamping), settings);
            var none = new NoExtraAcceleration();
            next.Step(ref none);
            Vector2 solved = rules.Resolve(next.Velocity, n, out bool rebounded);
            solved = CapTranslation(solved, h, maxTranslation);
            Vector2 moved = touch.CenterOfMass + h * solved;
            separation += h * Vector2.Dot(solved - rules.SurfaceVelocity, n); // separations change at the speed relative to the surface
            moved = PushOut(moved, n, separation, k_Baumgarte, k_PositionIterations, -3f * EngineContact.k_LinearSlop);
            return new BounceContact(shifted, solved, step, touch.CenterOfMass, moved,
                rules.Friction, rules.Restitution, rebounded, false);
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
                float correction = Math.Max(-k_MaxLinearCorrection, Math.Min(0f, baumgarte * (separation + EngineContact.k_LinearSlop)));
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
