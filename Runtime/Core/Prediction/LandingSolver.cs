using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Predicts where and when a body in flight first touches a surface. Engine-free and allocation-free:
    /// the world is reached through generic, constrained casters, results are structs,
    /// and the optional path goes into a caller-owned span.
    /// </summary>
    public static partial class LandingSolver
    {
        /// <summary>Predicts the landing of <paramref name="launch"/> under <paramref name="settings"/>.</summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">The state at the start of the prediction.</param>
        /// <param name="settings">Model, step, limits and gravity tweaks.</param>
        /// <param name="caster">Sweeps the probe against the world.</param>
        /// <returns>The result; never throws for bad input (see <see cref="LandingStatus"/>).</returns>
        public static LandingResult Predict<TCaster>(in LaunchState launch, in PredictionSettings settings, ref TCaster caster)
            where TCaster : ISegmentCaster
        {
            var hook = new NoExtraAcceleration();
            return Predict(launch, settings, ref caster, ref hook, Span<Vector2>.Empty, out _, out _);
        }

        /// <summary>Predicts the landing and writes the path into <paramref name="path"/>.</summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">The state at the start of the prediction.</param>
        /// <param name="settings">Model, step, limits and gravity tweaks.</param>
        /// <param name="caster">Sweeps the probe against the world.</param>
        /// <param name="path">Caller-owned buffer for the path: the launch position, every step's position up to the contact, then the landing body position (or the last position searched).</param>
        /// <param name="pathCount">How many points were written.</param>
        /// <param name="pathTruncated">True when the buffer filled before the path ended (it then holds the first points).</param>
        /// <returns>The result; never throws for bad input (see <see cref="LandingStatus"/>).</returns>
        public static LandingResult Predict<TCaster>(
            in LaunchState launch, in PredictionSettings settings, ref TCaster caster,
            Span<Vector2> path, out int pathCount, out bool pathTruncated)
            where TCaster : ISegmentCaster
        {
            var hook = new NoExtraAcceleration();
            return Predict(launch, settings, ref caster, ref hook, path, out pathCount, out pathTruncated);
        }

        /// <summary>Predicts the landing with a controller's own extra acceleration (fixed-step model only) and writes the path.</summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="THook">The acceleration hook; a struct, never boxed.</typeparam>
        /// <param name="launch">The state at the start of the prediction.</param>
        /// <param name="settings">Model, step, limits and gravity tweaks.</param>
        /// <param name="caster">Sweeps the probe against the world.</param>
        /// <param name="hook">Extra acceleration per step. With the analytic or paper model a hook gives <see cref="LandingStatus.InvalidSettings"/> (their closed forms cannot follow it).</param>
        /// <param name="path">Caller-owned buffer for the path (may be empty).</param>
        /// <param name="pathCount">How many points were written.</param>
        /// <param name="pathTruncated">True when the buffer filled before the path ended.</param>
        /// <returns>The result; never throws for bad input (see <see cref="LandingStatus"/>).</returns>
        public static LandingResult Predict<TCaster, THook>(
            in LaunchState launch, in PredictionSettings settings, ref TCaster caster, ref THook hook,
            Span<Vector2> path, out int pathCount, out bool pathTruncated)
            where TCaster : ISegmentCaster
            where THook : struct, IAccelerationHook
        {
            var writer = new PathWriter(path);
            LandingResult result = Solve(launch, settings, ref caster, ref hook, ref writer);
            pathCount = writer.Count;
            pathTruncated = writer.Truncated;
            return result;
        }

        static LandingResult Solve<TCaster, THook>(
            in LaunchState launch, in PredictionSettings settings, ref TCaster caster, ref THook hook, ref PathWriter path)
            where TCaster : ISegmentCaster
            where THook : struct, IAccelerationHook
        {
            bool hasHook = typeof(THook) != typeof(NoExtraAcceleration);
            if (settings.ValidateMotion() != SettingsProblem.None || (hasHook && settings.Model != MotionModel.FixedStep))
                return LandingResult.Without(LandingStatus.InvalidSettings, 0);
            if (!launch.IsValid)
                return LandingResult.Without(LandingStatus.InvalidLaunch, 0);
            if (!caster.SupportsProbe)
                return LandingResult.Without(LandingStatus.UnsupportedProbe, 0);

            var gravity = new ControllerGravity(launch, settings);
            path.Add(launch.Position);
            if (!hasHook && launch.Velocity == Vector2.Zero && gravity.AccelerationFor(Vector2.Zero) == Vector2.Zero)
                return LandingResult.Without(LandingStatus.Stationary, 0);

            return settings.Model == MotionModel.FixedStep
                ? SearchFixedStep(launch, settings, gravity, ref caster, ref hook, ref path)
                : SearchAnalytic(launch, settings, gravity, ref caster, ref path);
        }
    }
}
