using System;
using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// Predicts a body's contacts past the first: each flight is a <see cref="LandingSolver"/> prediction (used as is), each
    /// contact is resolved the way Box2D 2.4 resolves it (<see cref="ContactResponse"/>; in the fixed-step model also the
    /// step in which it happens and the push-out, see <c>BounceSolver.FixedStep.cs</c>), and the next flight starts from the
    /// velocity and position the body leaves with. Engine-free, allocation-free (contacts go into a caller-owned span),
    /// never throws. Exact for bodies with frozen rotation; see <c>Documentation~/how-it-works.md</c> for the rules.
    /// </summary>
    internal static partial class BounceSolver
    {
        /// <summary>Speed below which a body that stopped bouncing counts as still rather than sliding (world units per second).</summary>
        public const float StillSpeed = 1e-3f;

        /// <summary>Predicts the contact sequence of <paramref name="launch"/> into <paramref name="contacts"/> against a static world.</summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMaterials">The surface material lookup; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">The state at the start of the sequence.</param>
        /// <param name="settings">Model, step and limits of every flight; <see cref="PredictionSettings.MaxTime"/> and <see cref="PredictionSettings.MaxSteps"/> bound the whole sequence.</param>
        /// <param name="bounce">How many contacts, the bounce threshold and the body's material (the bounce fields of <paramref name="settings"/> are not read).</param>
        /// <param name="caster">Sweeps the probe against the world.</param>
        /// <param name="materials">The material of each surface, by the caster's surface id.</param>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <returns>Why the sequence stopped, how many contacts were written and the casts spent; never throws.</returns>
        public static BounceResult Predict<TCaster, TMaterials>(
            in LaunchState launch, in PredictionSettings settings, in BounceSettings bounce,
            ref TCaster caster, ref TMaterials materials, Span<BounceContact> contacts)
            where TCaster : ISegmentCaster
            where TMaterials : ISurfaceMaterials
        {
            var still = new StaticSurfaces();
            return Predict(launch, settings, bounce, ref caster, ref materials, ref still, contacts);
        }

        /// <summary>
        /// Predicts the contact sequence on terrain that may move: each contact is solved on the body's velocity relative to
        /// the surface (a Box2D kinematic body has infinite mass), and the surface's velocity is added back.
        /// </summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMaterials">The surface material lookup; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMotion">The surface velocity lookup (for example a copy of a <see cref="MovingTerrainCaster{TStatic}"/>).</typeparam>
        /// <param name="launch">The state at the start of the sequence.</param>
        /// <param name="settings">Model, step and limits of every flight; they bound the whole sequence.</param>
        /// <param name="bounce">How many contacts, the bounce threshold and the body's material (the bounce fields of <paramref name="settings"/> are not read).</param>
        /// <param name="caster">Sweeps the probe against the world (queries carry times from the start of the sequence).</param>
        /// <param name="materials">The material of each surface, by the caster's surface id.</param>
        /// <param name="motion">The velocity of each surface at a contact.</param>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <returns>Why the sequence stopped, how many contacts were written and the casts spent; never throws.</returns>
        public static BounceResult Predict<TCaster, TMaterials, TMotion>(
            in LaunchState launch, in PredictionSettings settings, in BounceSettings bounce,
            ref TCaster caster, ref TMaterials materials, ref TMotion motion, Span<BounceContact> contacts)
            where TCaster : ISegmentCaster
            where TMaterials : ISurfaceMaterials
            where TMotion : ISurfaceMotion =>
            Predict(launch, settings, bounce, ref caster, ref materials, ref motion, contacts, Span<Vector2>.Empty, out _, out _);

        /// <summary>
        /// As the other overloads, and writes the path of every flight into <paramref name="path"/>: each flight's start, its steps
        /// and its touch (the body position of <see cref="BounceContact.Contact"/>, at <see cref="BounceContact.PathIndex"/>), then
        /// the next flight from where the body leaves the surface; the last flight ends where the sequence stopped.
        /// </summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMaterials">The surface material lookup; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMotion">The surface velocity lookup (<see cref="StaticSurfaces"/> for a world that does not move).</typeparam>
        /// <param name="launch">The state at the start of the sequence.</param>
        /// <param name="settings">Model, step and limits of every flight; they bound the whole sequence.</param>
        /// <param name="bounce">How many contacts, the bounce threshold and the body's material (the bounce fields of <paramref name="settings"/> are not read).</param>
        /// <param name="caster">Sweeps the probe against the world (queries carry times from the start of the sequence).</param>
        /// <param name="materials">The material of each surface, by the caster's surface id.</param>
        /// <param name="motion">The velocity of each surface at a contact.</param>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <param name="path">Caller-owned buffer for the path of the centre (may be empty).</param>
        /// <param name="pathCount">Points written.</param>
        /// <param name="pathTruncated">True when the path buffer filled first (it then holds the first points).</param>
        /// <returns>Why the sequence stopped, how many contacts were written and the casts spent; never throws.</returns>
        public static BounceResult Predict<TCaster, TMaterials, TMotion>(
            in LaunchState launch, in PredictionSettings settings, in BounceSettings bounce,
            ref TCaster caster, ref TMaterials materials, ref TMotion motion, Span<BounceContact> contacts,
            Span<Vector2> path, out int pathCount, out bool pathTruncated)
            where TCaster : ISegmentCaster
            where TMaterials : ISurfaceMaterials
            where TMotion : ISurfaceMotion
        {
            pathCount = 0;
            pathTruncated = false;
            if (settings.ValidateMotion() != SettingsProblem.None || bounce.Validate() != BounceProblem.None)
                return new BounceResult(BounceStatus.InvalidSettings, 0, false, 0, 0f);

            bool fixedStep = settings.Model == MotionModel.FixedStep;
            double step = settings.ActiveStep;
            int totalSteps = settings.EffectiveSteps;
            double horizon = totalSteps * step;
            LaunchState flight = launch;
            int stepsDone = 0;       // fixed-step: whole physics steps before the current flight
            double timeDone = 0.0;   // seconds before the current flight
            int casts = 0;
            int count = 0;

            while (true)
            {
                PredictionSettings leg = settings;
                if (fixedStep)
                {
                    leg.MaxSteps = totalSteps - stepsDone;
                    leg.MaxTime = PredictionLimits.MaxPredictionTime;
                }
                else
                {
                    leg.MaxSteps = PredictionLimits.MaxSteps;
                    leg.MaxTime = (float)(horizon - timeDone);
                }
                if (leg.MaxSteps < 1 || !(leg.MaxTime >= PredictionLimits.MinTimeStep))
                    return new BounceResult(BounceStatus.TimeLimit, count, false, casts, (float)horizon);

                var shifted = new TimeShiftedCaster<TCaster>(caster, (float)timeDone);
                LandingResult touch = LandingSolver.Predict(flight, leg, ref shifted, path.Slice(pathCount), out int written, out bool cut);
                caster = shifted.Inner;
                pathCount += written;
                pathTruncated |= cut;
                casts += touch.CastCount;
                if (touch.Status != LandingStatus.Landed)
                    return new BounceResult(StopStatus(touch.Status, count), count, false, casts,
                        touch.Status == LandingStatus.NoLanding ? (float)horizon : (float)timeDone);

                if (count == contacts.Length)
                    return new BounceResult(BounceStatus.BufferFull, count, true, casts, (float)timeDone);

                SurfaceMaterial surface = materials.GetMaterial(touch.SurfaceId);
                if (!surface.IsValid)
                    return new BounceResult(BounceStatus.InvalidSettings, count, false, casts, (float)timeDone);
                SurfaceMaterial.Combine(bounce.BodyMaterial, surface, out float friction, out float restitution);

                Vector2 surfaceVelocity = motion.GetSurfaceVelocity(touch.SurfaceId, touch.Point, (float)(timeDone + touch.Time));
                if (!FiniteMath.IsFinite(surfaceVelocity))
                    return new BounceResult(BounceStatus.InvalidSettings, count, false, casts, (float)timeDone);
                var rules = new ContactRules(friction, restitution, bounce.BounceThreshold, surfaceVelocity);
                BounceContact contact = fixedStep
                    ? ResolveFixedStep(touch, flight, settings, rules, stepsDone, ref shifted, ref casts)
                    : ResolveAnalytic(touch, settings, rules, timeDone);
                caster = shifted.Inner; // the fixed-step resolve may have cast too
                contacts[count++] = contact.WithPathIndex(pathTruncated || pathCount == 0 ? -1 : pathCount - 1);

                timeDone = fixedStep ? contact.ResolvedStep * step : contact.Contact.Time;
                stepsDone = contact.ResolvedStep;
                if (!contact.Bounced)
                {
                    BounceStatus rest = (contact.VelocityAfter - surfaceVelocity).Length() <= StillSpeed ? BounceStatus.AtRest : BounceStatus.Sliding;
                    return new BounceResult(rest, count, false, casts, (float)timeDone);
                }
                if (count >= bounce.MaxContacts)
                    return new BounceResult(BounceStatus.MaxContacts, count, false, casts, (float)timeDone);

                flight = new LaunchState(contact.PositionAfter, contact.VelocityAfter, launch.Gravity, launch.GravityScale, launch.LinearDamping);
            }
        }

        /// <summary>Maps a flight that did not land to the sequence's status.</summary>
        static BounceStatus StopStatus(LandingStatus status, int count)
        {
            switch (status)
            {
                case LandingStatus.NoLanding: return BounceStatus.TimeLimit;
                case LandingStatus.StartedInside: return BounceStatus.StartedInside;
                case LandingStatus.Stationary: return count == 0 ? BounceStatus.Stationary : BounceStatus.AtRest;
                case LandingStatus.InvalidLaunch: return count == 0 ? BounceStatus.InvalidLaunch : BounceStatus.LeftWorld;
                case LandingStatus.UnsupportedProbe: return BounceStatus.UnsupportedProbe;
                case LandingStatus.InvalidSettings: return BounceStatus.InvalidSettings;
                default: return BounceStatus.LeftWorld;
            }
        }

        /// <summary>
        /// Analytic and paper models: the contact is an instant on the true curve. The body leaves the touch point at the
        /// touch time with the solved velocity; no step structure, no push-out.
        /// </summary>
        static BounceContact ResolveAnalytic(in LandingResult touch, in PredictionSettings settings, in ContactRules rules, double timeDone)
        {
            Vector2 after = rules.Resolve(touch.ImpactVelocity, touch.Normal, out bool bounced);
            double time = timeDone + touch.Time;
            int step = (int)Math.Max(1.0, Math.Ceiling(time / settings.TimeStep - 1e-9));
            LandingResult shifted = Shift(touch, time, step);
            return new BounceContact(shifted, after, step, touch.CenterOfMass, touch.CenterOfMass, rules.Friction, rules.Restitution, bounced, false);
        }

        /// <summary>The touch with its time and step counted from the start of the sequence.</summary>
        static LandingResult Shift(in LandingResult touch, double time, int step) =>
            new LandingResult(touch.Status, touch.Point, touch.CenterOfMass, touch.Normal, (float)time, step,
                touch.ImpactVelocity, touch.SurfaceAngle, touch.Surface, touch.CastCount, touch.SurfaceId);
    }
}
