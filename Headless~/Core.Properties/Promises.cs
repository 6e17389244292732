using System;
using System.Globalization;
using System.Numerics;

namespace Touchdown.Properties
{
    /// <summary>
    /// The documented promises of one prediction, checked against independent rules (<see cref="DocumentedRules"/>,
    /// <see cref="ControllerCurve"/>) rather than against the solver's own helpers. Throws <see cref="PropertyViolation"/>.
    /// </summary>
    public static partial class Promises
    {
        [ThreadStatic] static Query s_Current; // printed with survey records

        /// <summary>Longest path re-cast segment by segment (longer, full-size runs would dominate the suite's time).</summary>
        const int k_BruteForceLimit = 5000;
        /// <summary>Checks a path-overload result: status, zeroed fields, work bound, path and, when landed, the contact.</summary>
        /// <param name="q">The query.</param>
        /// <param name="run">What the solver returned.</param>
        /// <param name="path">The path buffer it wrote (at least EffectiveSteps + 2 long for valid settings).</param>
        /// <param name="surfaceCount">Highest surface id the world can report.</param>
        public static void Check(Query q, QueryRunner runner, in RunOutput run, ReadOnlySpan<Vector2> path, int surfaceCount)
        {
            s_Current = q;
            LandingResult r = run.Result;
            PredictionSettings s = q.Settings;
            Ensure(Enum.IsDefined(typeof(LandingStatus), r.Status) && r.Status != LandingStatus.None, "status is a defined, non-None value", r);
            Ensure(run.CasterCasts == r.CastCount, "CastCount equals the casts the caster received", r, run.CasterCasts);
            Ensure(!run.Truncated, "a path buffer of EffectiveSteps + 2 never truncates", r);

            bool settingsValid = DocumentedRules.SettingsValid(s);
            Ensure((s.Validate() == SettingsProblem.None) == settingsValid, "Validate() agrees with the documented ranges", r, (int)s.Validate());
            Ensure(q.Launch.IsValid == DocumentedRules.LaunchValid(q.Launch), "LaunchState.IsValid agrees with the documented ranges", r);

            LandingStatus rejected = !DocumentedRules.MotionValid(s) || (q.UseHook && s.Model != MotionModel.FixedStep) ? LandingStatus.InvalidSettings
                : !DocumentedRules.LaunchValid(q.Launch) ? LandingStatus.InvalidLaunch
                : q.Caster == CasterChoice.Unsupported ? LandingStatus.UnsupportedProbe
                : DocumentedRules.Stationary(q.Launch, s, q.UseHook) ? LandingStatus.Stationary
                : LandingStatus.None;
            if (rejected != LandingStatus.None)
            {
                Ensure(r.Status == rejected, "rejected with the documented status (detail: expected LandingStatus value)", r, (int)rejected);
                Ensure(r.CastCount == 0, "a rejected query casts nothing", r);
                Ensure(run.PathCount <= 1 && (run.PathCount == 0 || ResultBits.Same(path[0], q.Launch.Position)),
                    "a rejected query writes at most the launch position", r);
                EnsureNoContact(r);
                return;
            }

            int steps = s.EffectiveSteps;
            float step = DocumentedRules.Step(s);
            Ensure(steps >= 1 && steps <= s.MaxSteps, "EffectiveSteps in [1, MaxSteps]", r, steps);
            Ensure(steps == s.MaxSteps || (double)steps * step >= s.MaxTime * (1 - 1e-6), "EffectiveSteps covers MaxTime unless capped by MaxSteps", r);
            Ensure(steps == 1 || (double)(steps - 1) * step < s.MaxTime, "EffectiveSteps is the smallest count covering MaxTime", r);
            Ensure(r.CastCount <= PredictionLimits.MaxCasts(steps), "CastCount ≤ MaxCasts(EffectiveSteps)", r, PredictionLimits.MaxCasts(steps));
            Ensure(run.PathCount >= 1 && ResultBits.Same(path[0], q.Launch.Position), "the path starts at the launch position", r);
            for (int i = 0; i < run.PathCount; i++)
                Ensure(DocumentedRules.Finite(path[i]) && Math.Abs(path[i].X) <= PredictionLimits.MaxCoordinate && Math.Abs(path[i].Y) <= PredictionLimits.MaxCoordinate,
                    "every path point is finite and inside MaxCoordinate (detail: index)", r, i);
            if (s.Model == MotionModel.FixedStep)
                FixedStepPath(q, path, run.PathCount, r);
            else
                CurvePath(q, path, r.Status == LandingStatus.Landed || r.Status == LandingStatus.StartedInside ? run.PathCount - 1 : run.PathCount, r);

            if (s.Model != MotionModel.Analytic && run.PathCount <= k_BruteForceLimit)
                BruteForce(q, runner, path, r.Status == LandingStatus.Landed || r.Status == LandingStatus.StartedInside ? r.Step : run.PathCount, r);

            switch (r.Status)
            {
                case LandingStatus.NoLanding:
                    Ensure(run.PathCount == steps + 1, "NoLanding searched every step (path of EffectiveSteps + 1 points)", r);
                    EnsureNoContact(r);
                    break;
                case LandingStatus.LeftWorld:
                    Ensure(run.PathCount <= steps, "LeftWorld stopped before the window ended", r);
                    EnsureNoContact(r);
                    break;
                case LandingStatus.Landed:
                case LandingStatus.StartedInside:
                    Contact(q, r, path, run.PathCount, steps, step, surfaceCount);
                    break;
                default:
                    throw new PropertyViolation("a valid, movable query ended " + r.Status + ": " + ResultBits.Describe(r));
            }
        }

        static void EnsureNoContact(in LandingResult r) => Ensure(
            r.Point == Vector2.Zero && r.CenterOfMass == Vector2.Zero && r.Normal == Vector2.Zero && r.Time == 0f && r.Step == 0
            && r.ImpactVelocity == Vector2.Zero && r.SurfaceAngle == 0f && r.Surface == SurfaceKind.None && r.SurfaceId == 0,
            "a result without contact has zero geometric fields", r);

        static Vector2 UpOf(in LaunchState l) =>
            l.Gravity.X * l.GravityScale == 0f && l.Gravity.Y * l.GravityScale == 0f ? Vector2.UnitY : -SceneGen.DownOf(l);

        static double Magnitude(Vector2 v) => Math.Max(Math.Abs(v.X), Math.Abs(v.Y));

        static double Ulp(double v) => Math.Max(Math.Abs(v), 1e-30) * 1.2e-7;

        /// <summary>Throws <see cref="PropertyViolation"/> naming the promise and the result when <paramref name="ok"/> is false.</summary>
        /// <param name="ok">Whether the promise holds.</param>
        /// <param name="promise">What was promised.</param>
        /// <param name="r">The result, printed on failure.</param>
        /// <param name="detail">A number printed on failure (NaN when unused); numbers, so passing checks never allocate.</param>
        /// <param name="detail2">A second number.</param>
        /// <param name="detail3">A third number.</param>
        public static void Ensure(bool ok, string promise, in LandingResult r, double detail = double.NaN, double detail2 = double.NaN, double detail3 = double.NaN)
        {
            if (ok)
                return;
            if (Survey.Enabled)
            {
                Survey.Record(promise + " [" + s_Current.Settings.Model + ", " + s_Current.Caster + "]", "\n  detail: " + detail + " " + detail2 + " " + detail3 + "\n  result: " + ResultBits.Describe(r) + s_Current);
                return;
            }
            throw new PropertyViolation("broken promise: " + promise + "\n  detail: " + detail.ToString("R", CultureInfo.InvariantCulture) + " "
                + detail2.ToString("R", CultureInfo.InvariantCulture) + " " + detail3.ToString("R", CultureInfo.InvariantCulture)
                + "\n  result: " + ResultBits.Describe(r));
        }
    }
}
