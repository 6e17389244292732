using System;
using System.Numerics;

namespace Touchdown
{
    public static partial class LandingSolver
    {
        /// <summary>
        /// Samples generated per block; conservative spans never cover more segments than this. Every block has this size,
        /// the first included: its conservative sweep bulges only against gravity (<see cref="PathBend"/>), so it stays narrow
        /// enough that a prediction starting in the air usually spends one cast on its first 32 steps. A body that starts
        /// within reach of a surface (jumping off the ground) makes that cast hit at once; its first step is then cast exactly
        /// and the rest of the block probed from there (<see cref="BlockSearch.FirstHit"/>).
        /// </summary>
        internal const int k_MaxBlock = 32;

        /// <summary>Casts allowed for refining hit segments in one prediction, beyond one cast per segment.</summary>
        internal const int k_RefinementBudget = PredictionLimits.MaxRefinementCasts;

        static LandingResult SearchFixedStep<TCaster, THook>(
            in LaunchState launch, in PredictionSettings settings, in ControllerGravity gravity,
            ref TCaster caster, ref THook hook, ref PathWriter path)
            where TCaster : ISegmentCaster
            where THook : struct, IAccelerationHook
        {
            var sampler = new FixedStepSampler<THook>(launch, settings, hook);
            var setup = new SearchBlock
            {
                Step = settings.FixedDeltaTime,
                Skin = settings.ContactOffset,
                Tolerance = settings.RefinementTolerance,
                EngineRule = true,
                Detection = settings.CollisionDetection,
                LastStep = settings.EffectiveSteps,
            };
            LandingResult result = SearchBlocks(ref sampler, setup, k_MaxBlock, gravity, settings, ref caster, ref path);
            hook = sampler.Hook; // the hook ran in the sampler: hand its state back as if used in place
            return result;
        }

        static LandingResult SearchAnalytic<TCaster>(
            in LaunchState launch, in PredictionSettings settings, in ControllerGravity gravity,
            ref TCaster caster, ref PathWriter path)
            where TCaster : ISegmentCaster
        {
            bool paper = settings.Model == MotionModel.Paper;
            var curve = new AnalyticTrajectory(launch, settings);
            var sampler = new CurveSampler(curve, settings.TimeStep);
            var setup = new SearchBlock
            {
                Step = settings.TimeStep,
                OnCurve = true,
                Refine = !paper,
                Curve = curve,
                Tolerance = settings.RefinementTolerance,
                RefinementBudget = k_RefinementBudget,
                LastStep = settings.EffectiveSteps,
            };
            // The paper casts every chord once: blocks of one segment, no conservative spans.
            return SearchBlocks(ref sampler, setup, paper ? 1 : k_MaxBlock, gravity, settings, ref caster, ref path);
        }

        /// <summary>
        /// The block loop of every model: take up to <paramref name="maxBlock"/> samples ahead, let <see cref="BlockSearch.FirstHit"/> find the
        /// earliest contact among them, and write the path up to it. Samples past the world's limits end the search.
        /// <paramref name="setup"/> holds the model's search settings (its samples are ignored).
        /// </summary>
        static LandingResult SearchBlocks<TSampler, TCaster>(
            ref TSampler sampler, in SearchBlock setup, int maxBlock, in ControllerGravity gravity, in PredictionSettings settings,
            ref TCaster caster, ref PathWriter path)
            where TSampler : struct, IPathSampler
            where TCaster : ISegmentCaster
        {
            Span<Vector2> positions = stackalloc Vector2[k_MaxBlock + 1];
            Span<Vector2> velocities = stackalloc Vector2[k_MaxBlock + 1];
            SearchBlock block = SearchBlock.Over(setup, positions);
            positions[0] = sampler.Start;
            int steps = block.LastStep;
            int done = 0;

            while (done < steps)
            {
                int n = Math.Min(maxBlock, steps - done);
                int inside = sampler.Fill(done + 1, n, positions, velocities);
                bool leftWorld = inside < n;
                n = inside;

                if (n > 0)
                {
                    block.Positions = positions.Slice(0, n + 1);
                    if (!block.OnCurve)
                        block.Bend = sampler.BlockBend(block.Positions);
                    block.StartTime = done * block.Step;
                    block.StepBase = done;
                    block.Guessing = true;
                    block.PeelAt = -1;
                    if (BlockSearch.FirstHit(ref caster, ref block, 0, n, true, out int segment, out CastHit hit, out float time))
                    {
                        // Delay 1 (fixed-step only): registered at pose segment + 1 by the next step's collide phase (EngineContact).
                        for (int i = 1; i <= segment + block.Delay; i++)
                            path.Add(positions[i]);
                        if (!InsideWorld(hit))
                            return LandingResult.Without(LandingStatus.LeftWorld, block.Casts);
                        path.Add(hit.CenterOfMass);
                        return Contact(hit, time, done + segment + 1 + block.Delay, sampler.ContactVelocity(time, velocities[segment + 1]),
                            gravity, settings, block.Casts, block.TimeOfImpact);
                    }
                    for (int i = 1; i <= n; i++)
                        path.Add(positions[i]);
                }
                if (leftWorld)
                    return LandingResult.Without(LandingStatus.LeftWorld, block.Casts);
                done += n;
                positions[0] = positions[n]; // the next block starts where this one ended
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
