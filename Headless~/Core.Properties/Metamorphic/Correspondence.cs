using System;
using System.Collections.Concurrent;
using System.Numerics;
using System.Text;
using System.Threading;

namespace Touchdown.Properties
{
    /// <summary>
    /// Compares a prediction with the prediction of a transformed copy (translated, rotated or mirrored), mapping the first
    /// result through the transform. Pairs whose answer is ill-conditioned, where rounding alone may legitimately change
    /// it, are skipped and counted by reason (the tests bound how many):
    /// <list type="bullet">
    /// <item><description>the contact time within rounding (or 1e-3 of a step) of a step boundary: it may move to the neighbouring step;</description></item>
    /// <item><description>the contact point within 5 mm of a segment end or box corner, or such a vertex within the probe's reach
    /// (bounding radius plus skin, plus 5 mm) of the body, where the probe may touch two surfaces at once: it may move to the neighbouring surface;</description></item>
    /// <item><description>grazing contacts, |normal · velocity direction| &lt; 0.15: a tiny change turns a touch into a miss;</description></item>
    /// <item><description>fixed-step flights with different rise and fall multipliers whose speed along gravity is within rounding of 0
    /// at the start of some step: rounding decides whether that step rises or falls.</description></item>
    /// </list>
    /// Either result being ill-conditioned skips the pair: a near-miss in one run shows up as an ill-conditioned hit in the other.
    /// Scenes keep shapes clear of the probe at launch (<see cref="ScenarioGen"/>), so overlaps at launch are not compared here.
    /// </summary>
    public sealed class Correspondence
    {
        readonly ConcurrentDictionary<string, long> m_SkipReasons = new ConcurrentDictionary<string, long>();
        long m_Compared, m_Skipped, m_Landed;

        /// <summary>Pairs compared in full.</summary>
        public long Compared => Interlocked.Read(ref m_Compared);

        /// <summary>Pairs skipped as ill-conditioned.</summary>
        public long Skipped => Interlocked.Read(ref m_Skipped);

        /// <summary>Compared pairs that landed (not just both missing).</summary>
        public long Landed => Interlocked.Read(ref m_Landed);

        /// <summary>Skips by reason, for the test log.</summary>
        /// <returns>One line.</returns>
        public string SkipReasons()
        {
            var text = new StringBuilder();
            foreach (var pair in m_SkipReasons)
                text.Append(pair.Key).Append('=').Append(pair.Value).Append(' ');
            return text.ToString();
        }

        /// <summary>
        /// Checks that <paramref name="b"/> (the result of the transformed scenario <paramref name="sb"/>) equals <paramref name="a"/>
        /// mapped by the transform. Rounding model: each float operation errs by one unit in the last place of the coordinates
        /// M involved; the fixed-step model accumulates one such error per step, the closed-form models a few in total, and
        /// rotated inputs add a relative 1e-7 of the distance travelled. A position error δ along the normal moves the contact
        /// time by δ / |n·v| and the body by |v| times that; the analytic model's refinement adds up to twice its tolerance.
        /// </summary>
        /// <param name="sa">The original scenario.</param>
        /// <param name="a">Its result.</param>
        /// <param name="sb">The transformed scenario.</param>
        /// <param name="b">Its result.</param>
        /// <param name="point">Maps a position of the original to the transformed world.</param>
        /// <param name="vector">Maps a direction or velocity.</param>
        public void Check(Scenario sa, in LandingResult a, Scenario sb, in LandingResult b, Func<Vector2, Vector2> point, Func<Vector2, Vector2> vector)
        {
            LandingResult landed = a.Status == LandingStatus.Landed ? a : b;
            Tolerances(sa, sb, landed, out double timeTolerance, out double positionTolerance, out double accel, out double speed);
            string reason = IllConditioned(sa, a, b, timeTolerance) ?? IllConditioned(sb, b, a, timeTolerance);
            if (reason != null)
            {
                Interlocked.Increment(ref m_Skipped);
                m_SkipReasons.AddOrUpdate(reason, 1, (_, n) => n + 1);
                return;
            }
            Interlocked.Increment(ref m_Compared);
            Require(a.Status == b.Status, "the transformed scenario ends with the same status", a, b);
            if (a.Status != LandingStatus.Landed)
                return;
            Interlocked.Increment(ref m_Landed);

            bool pointLike = PointLike(sa);
            Require(a.Step == b.Step, "the contact happens in the same step", a, b);
            Require(!pointLike || a.SurfaceId == b.SurfaceId, "the same surface is hit", a, b);
            Require(Math.Abs(a.Time - b.Time) <= timeTolerance, "the contact time is unchanged", a, b, timeTolerance);
            Require(Vector2.Distance(point(a.CenterOfMass), b.CenterOfMass) <= positionTolerance, "the body position moves with the transform", a, b, positionTolerance);
            Require(!pointLike || Vector2.Distance(point(a.Point), b.Point) <= positionTolerance, "the contact point moves with the transform", a, b, positionTolerance);
            Require(Vector2.Distance(vector(a.Normal), b.Normal) <= 1e-3 + positionTolerance, "the normal turns with the transform", a, b);
            Require(Vector2.Distance(vector(a.ImpactVelocity), b.ImpactVelocity) <= accel * timeTolerance + 1e-6 * speed + 1e-5,
                "the impact velocity turns with the transform", a, b);
            // The angle follows the normal, so it gets the normal's tolerance: unit normals d apart differ by at most
            // 2·asin(d/2) radians. (A fixed 0.05° was tighter than the normal's own check on short, far-translated edges.)
            double normalTolerance = 1e-3 + positionTolerance;
            double angleTolerance = 2 * Math.Asin(Math.Min(1.0, normalTolerance / 2)) * (180 / Math.PI) + 1e-4;
            Require(Math.Abs(a.SurfaceAngle - b.SurfaceAngle) <= angleTolerance, "the surface angle from up is unchanged", a, b, angleTolerance);
            float band = sa.Settings.MaxGroundAngle;
            if (Math.Abs(a.SurfaceAngle - band) > 0.05 && Math.Abs(a.SurfaceAngle - (180 - band)) > 0.05)
                Require(a.Surface == b.Surface, "the surface kind is unchanged", a, b);
        }

        static bool PointLike(Scenario s) => s.Caster == CasterChoice.SegmentTest || s.Probe.Kind == CastShape.Ray || s.Probe.Kind == CastShape.Circle;

        static void Tolerances(Scenario sa, Scenario sb, in LandingResult r, out double time, out double position, out double accel, out double speed)
        {
            PredictionSettings s = sa.Settings;
            speed = Math.Max(sa.Launch.Velocity.Length(), r.ImpactVelocity.Length());
            accel = (sa.Launch.Gravity * sa.Launch.GravityScale).Length() * Math.Max(s.RiseGravityMultiplier, s.FallGravityMultiplier);
            double t = r.Time;
            double m = Math.Max(Magnitude(sa.Launch.Position), Magnitude(sb.Launch.Position)) + speed * t + accel * t * t + 1;
            double operations = s.Model == MotionModel.FixedStep ? r.Step + 8 : 8;
            double delta = operations * 1.2e-7 * m + 1e-7 * (speed * t + accel * t * t);
            double refine = s.Model == MotionModel.Analytic ? 2 * s.RefinementTolerance : 0;
            double approach = Math.Max(Math.Abs(Vector2.Dot(r.Normal, r.ImpactVelocity)), 1e-3);
            time = (8 * delta + refine) / approach + 4 * 1.2e-7 * t + 1e-6;
            position = speed * time + 8 * delta + refine + 1e-5;
        }

        static string IllConditioned(Scenario s, in LandingResult r, in LandingResult other, double timeTolerance)
        {
            if (s.Settings.Model == MotionModel.FixedStep && s.Settings.RiseGravityMultiplier != s.Settings.FallGravityMultiplier
                && ApexAtAStep(s, Math.Max(Math.Max(r.Step, other.Step), r.Status == LandingStatus.Landed && other.Status == LandingStatus.Landed ? 0 : s.Settings.EffectiveSteps)))
                return "apex-at-a-step";
            if (r.Status != LandingStatus.Landed)
                return null;
            float step = DocumentedRules.Step(s.Settings);
            double fromStart = r.Time - (r.Step - 1) * (double)step, toEnd = r.Step * (double)step - r.Time;
            double margin = Math.Max(1e-3 * step, 2 * timeTolerance);
            if (fromStart < margin || toEnd < margin)
                return "step-boundary";
            float speed = r.ImpactVelocity.Length();
            if (speed > 0f && Math.Abs(Vector2.Dot(r.Normal, r.ImpactVelocity)) < 0.15f * speed)
                return "grazing";
            float reach = (s.Caster == CasterChoice.Reference ? 0.5f * s.Probe.Size.Length() : 0f) + s.Settings.ContactOffset;
            foreach (Vector2 v in s.Scene.Vertices())
            {
                if (Vector2.Distance(v, r.Point) < 5e-3f || Vector2.Distance(v, r.CenterOfMass) < reach + 5e-3f)
                    return "vertex";
            }
            return null;
        }

        /// <summary>
        /// Replays the fixed-step recurrence in double (gravity by the rise or fall multiplier, damping, terminal speed, speed cap)
        /// and reports whether the speed along gravity is within rounding of 0 at the start of any of the first <paramref name="steps"/> steps.
        /// </summary>
        static bool ApexAtAStep(Scenario s, int steps)
        {
            PredictionSettings p = s.Settings;
            Vector2 g = s.Launch.Gravity * s.Launch.GravityScale, down = SceneGen.DownOf(s.Launch);
            double h = p.FixedDeltaTime, vx = s.Launch.Velocity.X, vy = s.Launch.Velocity.Y;
            for (int i = 0; i <= steps; i++)
            {
                double u = vx * down.X + vy * down.Y, speed = Math.Sqrt(vx * vx + vy * vy);
                if (Math.Abs(u) <= 1e-5 * (speed + h * g.Length()) && !(i == 0 && speed == 0))
                    return true; // (a launch exactly at rest is exact in every frame)
                double k = u < 0 ? p.RiseGravityMultiplier : p.FallGravityMultiplier;
                vx = (vx + h * g.X * k) / (1 + h * s.Launch.LinearDamping);
                vy = (vy + h * g.Y * k) / (1 + h * s.Launch.LinearDamping);
                u = vx * down.X + vy * down.Y;
                if (p.TerminalSpeed > 0f && u > p.TerminalSpeed) // 0 = no cap
                {
                    vx -= (u - p.TerminalSpeed) * down.X;
                    vy -= (u - p.TerminalSpeed) * down.Y;
                }
                speed = Math.Sqrt(vx * vx + vy * vy);
                if (speed > p.MaxTranslationSpeed)
                {
                    vx *= p.MaxTranslationSpeed / speed;
                    vy *= p.MaxTranslationSpeed / speed;
                }
            }
            return false;
        }

        static double Magnitude(Vector2 v) => Math.Max(Math.Abs(v.X), Math.Abs(v.Y));

        static void Require(bool ok, string promise, in LandingResult a, in LandingResult b, double tolerance = double.NaN)
        {
            if (!ok)
            {
                throw new PropertyViolation("broken metamorphic promise: " + promise + " (tolerance " + tolerance + ")\n  original:    "
                    + ResultBits.Describe(a) + "\n  transformed: " + ResultBits.Describe(b));
            }
        }
    }
}
