using System;
using System.Numerics;

namespace Touchdown
{
    public static partial class LandingSolver
    {
        /// <summary>Samples generated per block; conservative spans never cover more segments than this.</summary>
        internal const int k_MaxBlock = 32;

        /// <summary>
        /// Segments in the first block. One, because a body that jumps off the ground starts within reach of it, so a
        /// conservative cast from there always hits; blocks double after each clear block.
        /// </summary>
        internal const int k_FirstBlock = 1;

        /// <summary>Casts allowed for refining hit segments in one prediction, beyond one cast per segment.</summary>
        internal const int k_RefinementBudget = PredictionLimits.MaxRefinementCasts;

        static LandingResult SearchFixedStep<TCaster, THook>(
            in LaunchState launch, in PredictionSettings settings, in ControllerGravity gravity,
            ref TCaster caster, ref THook hook, ref PathWriter path)
            where TCaster : ISegmentCaster
            where THook : struct, IAccelerationHook
        {
            Span<Vector2> positions = stackalloc Vector2[k_MaxBlock + 1];
            Span<Vector2> velocities = stackalloc Vector2[k_MaxBlock + 1];
            var integrator = new FixedStepIntegrator(launch, settings);
            int steps = settings.EffectiveSteps;
            var block = new SearchBlock
            {
                Positions = positions,
                Step = settings.FixedDeltaTime,
                Skin = settings.ContactOffset,
                Tolerance = settings.RefinementTolerance,
                EngineRule = true,
                Detection = settings.CollisionDetection,
                LastStep = steps,
            };
            int done = 0;
            int size = k_FirstBlock;

            while (done < steps)
            {
                int n = Math.Min(size, steps - done);
                positions[0] = integrator.Position;
                bool leftWorld = false;
                for (int j = 1; j <= n; j++)
                {
                    integrator.Step(ref hook);
                    if (!FiniteMath.IsWithin(integrator.Position, PredictionLimits.MaxCoordinate) || !FiniteMath.IsFinite(integrator.Velocity))
                    {
                        leftWorld = true;
                        n = j - 1;
                        break;
                    }
                    positions[j] = integrator.Position;
                    velocities[j] = integrator.Velocity;
                }

                if (n > 0)
                {
                    block.Positions = positions.Slice(0, n + 1);
                    block.StartTime = done * (double)settings.FixedDeltaTime;
                    block.StepBase = done;
                    if (BlockSearch.FirstHit(ref caster, ref block, 0, n, true, out int segment, out CastHit hit, out float time))
                    {
                        // Delay 1: registered at pose segment + 1 by the next step's collide phase (EngineContact).
                        for (int i = 1; i <= segment + block.Delay; i++)
                            path.Add(positions[i]);
                        if (!InsideWorld(hit))
                            return LandingResult.Without(LandingStatus.LeftWorld, block.Casts);
                        path.Add(hit.CenterOfMass);
                        return Contact(hit, time, done + segment + 1 + block.Delay, velocities[segment + 1], gravity, settings, block.Casts,
                            block.TimeOfImpact);
                    }
                    for (int i = 1; i <= n; i++)
                        path.Add(positions[i]);
                }
                if (leftWorld)
                    return LandingResult.Without(LandingStatus.LeftWorld, block.Casts);
                done += n;
                size = Math.Min(2 * size, k_MaxBlock);
            }
            return LandingResult.Without(LandingStatus.NoLanding, block.Casts);
        }

        static LandingResult SearchAnalytic<TCaster>(
            in LaunchState launch, in PredictionSettings settings, in ControllerGravity gravity,
            ref TCaster caster, ref PathWriter path)
            where TCaster : ISegmentCaster
        {
            Span<Vector2> positions = stackalloc Vector2[k_MaxBlock + 1];
            bool paper = settings.Model == MotionModel.Paper;
            var curve = new AnalyticTrajectory(launch, settings);
            var block = new SearchBlock
            {
                Positions = positions,
                Step = settings.TimeStep,
                OnCurve = true,
                Refine = !paper,
                Curve = curve,
                Tolerance = settings.RefinementTolerance,
                RefinementBudget = k_RefinementBudget,
            };
            double dt = settings.TimeStep;
            int steps = settings.EffectiveSteps;
            int done = 0;
            int size = paper ? 1 : k_FirstBlock; // the paper casts every chord once: no conservative spans

            while (done < steps)
            {
                int n = Math.Min(size, steps - done);
                positions[0] = curve.PositionAt((float)(done * dt));
                bool leftWorld = false;
                for (int j = 1; j <= n; j++)
                {
                    Vector2 p = curve.PositionAt((float)((done + j) * dt));
                    if (!FiniteMath.IsWithin(p, PredictionLimits.MaxCoordinate))
                    {
                        leftWorld = true;
                        n = j - 1;
                        break;
                    }
                    positions[j] = p;
                }

                if (n > 0)
                {
                    block.Positions = positions.Slice(0, n + 1);
                    block.StartTime = done * dt;
                    if (BlockSearch.FirstHit(ref caster, ref block, 0, n, true, out int segment, out CastHit hit, out float time))
                    {
                        for (int i = 1; i <= segment; i++)
                            path.Add(positions[i]);
                        if (!InsideWorld(hit))
                            return LandingResult.Without(LandingStatus.LeftWorld, block.Casts);
                        path.Add(hit.CenterOfMass);
                        return Contact(hit, time, done + segment + 1, curve.VelocityAt(time), gravity, settings, block.Casts);
                    }
                    for (int i = 1; i <= n; i++)
                        path.Add(positions[i]);
                }
                if (leftWorld)
                    return LandingResult.Without(LandingStatus.LeftWorld, block.Casts);
                done += n;
                size = paper ? 1 : Math.Min(2 * size, k_MaxBlock);
            }
            return LandingResult.Without(LandingStatus.NoLanding, block.Casts);
        }

        /// <summary>A contact beyond <see cref="PredictionLimits.MaxCoordinate"/> (a path just inside the limit touching something just outside) is <see cref="LandingStatus.LeftWorld"/>, like the path itself.</summary>
        static bool InsideWorld(in CastHit hit) =>
            FiniteMath.IsWithin(hit.CenterOfMass, PredictionLimits.MaxCoordinate) && FiniteMath.IsWithin(hit.Point, PredictionLimits.MaxCoordinate);

        /// <summary>Turns the caster's hit into a result: a contact at time 0 is <see cref="LandingStatus.StartedInside"/>; later it is a landing.</summary>
        static LandingResult Contact(in CastHit hit, float time, int step, Vector2 velocity, in ControllerGravity gravity,
            in PredictionSettings settings, int casts, bool timeOfImpact = false)
        {
            bool atLaunch = time <= 0f; // touching (or inside) at the very launch: the body is grounded now, not landing later
            // Normalised in double: float squares of a tiny (denormal) normal lose precision and break unit length.
            double nx = hit.Normal.X, ny = hit.Normal.Y;
            double length = Math.Sqrt(nx * nx + ny * ny);
            Vector2 normal = length > 0.0 && !double.IsInfinity(length) ? new Vector2((float)(nx / length), (float)(ny / length)) : gravity.Up;
            float angle = SurfaceClassifier.AngleFromUp(normal, gravity.Up);
            return new LandingResult(
                atLaunch ? LandingStatus.StartedInside : LandingStatus.Landed,
                hit.Point, hit.CenterOfMass, normal, atLaunch ? 0f : time, step, velocity, angle,
                SurfaceClassifier.Classify(angle, settings.MaxGroundAngle), casts, hit.SurfaceId, timeOfImpact && !atLaunch);
        }
    }
}
