using System;
using System.Numerics;

namespace Touchdown
{
    // Prediction past the first contact: bounces, slides and moving terrain (Documentation~/how-it-works.md, "Bounces").
    public static partial class LandingSolver
    {
        /// <summary>
        /// Predicts the body's contacts past the first against a world that does not move: each flight is a
        /// <see cref="Predict{TCaster}(in LaunchState, in PredictionSettings, ref TCaster)"/> prediction, each contact is
        /// resolved the way Box2D 2.4 resolves it (friction and restitution of the two materials, Unity's bounce threshold),
        /// and the next flight starts from the velocity the body leaves with. Exact for bodies with frozen rotation.
        /// </summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMaterials">The surface material lookup; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">The state at the start of the sequence.</param>
        /// <param name="settings">Model, step and limits of every flight (<see cref="PredictionSettings.MaxTime"/> and <see cref="PredictionSettings.MaxSteps"/> bound the whole sequence), and the bounce fields <see cref="PredictionSettings.MaxContacts"/>, <see cref="PredictionSettings.BounceThreshold"/>, <see cref="PredictionSettings.BodyMaterial"/>.</param>
        /// <param name="caster">Sweeps the probe against the world.</param>
        /// <param name="materials">The material of each surface, by the caster's surface id.</param>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <returns>Why the sequence stopped, how many contacts were written and the casts spent; never throws.</returns>
        public static BounceResult PredictBounces<TCaster, TMaterials>(
            in LaunchState launch, in PredictionSettings settings, ref TCaster caster, ref TMaterials materials,
            Span<BounceContact> contacts)
            where TCaster : ISegmentCaster
            where TMaterials : ISurfaceMaterials
        {
            var still = new StaticSurfaces();
            return BounceSolver.Predict(launch, settings, BounceSettings.From(settings), ref caster, ref materials, ref still,
                contacts, Span<Vector2>.Empty, out _, out _);
        }

        /// <summary>
        /// As <see cref="PredictBounces{TCaster, TMaterials}(in LaunchState, in PredictionSettings, ref TCaster, ref TMaterials, Span{BounceContact})"/>, and writes the path of every flight into
        /// <paramref name="path"/>: each flight's start, its steps and its touch (at <see cref="BounceContact.PathIndex"/>),
        /// then the next flight from where the body leaves the surface; the last flight ends where the sequence stopped.
        /// </summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMaterials">The surface material lookup; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">The state at the start of the sequence.</param>
        /// <param name="settings">Model, step, limits and the bounce fields.</param>
        /// <param name="caster">Sweeps the probe against the world.</param>
        /// <param name="materials">The material of each surface, by the caster's surface id.</param>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <param name="path">Caller-owned buffer for the path of the centre of mass (may be empty).</param>
        /// <param name="pathCount">Points written.</param>
        /// <param name="pathTruncated">True when the path buffer filled first (it then holds the first points).</param>
        /// <returns>Why the sequence stopped, how many contacts were written and the casts spent; never throws.</returns>
        public static BounceResult PredictBounces<TCaster, TMaterials>(
            in LaunchState launch, in PredictionSettings settings, ref TCaster caster, ref TMaterials materials,
            Span<BounceContact> contacts, Span<Vector2> path, out int pathCount, out bool pathTruncated)
            where TCaster : ISegmentCaster
            where TMaterials : ISurfaceMaterials
        {
            var still = new StaticSurfaces();
            return BounceSolver.Predict(launch, settings, BounceSettings.From(settings), ref caster, ref materials, ref still,
                contacts, path, out pathCount, out pathTruncated);
        }

        /// <summary>
        /// As <see cref="PredictBounces{TCaster, TMaterials}(in LaunchState, in PredictionSettings, ref TCaster, ref TMaterials, Span{BounceContact})"/> on terrain that may move (moving platforms): each contact is
        /// solved on the body's velocity relative to the surface (a Box2D kinematic body has infinite mass) and the surface's
        /// velocity is added back. A caster of moving terrain usually implements <see cref="ISurfaceMotion"/> itself: pass the
        /// same variable as both <paramref name="caster"/> and <paramref name="motion"/> (<c>ref caster, ref materials, ref caster</c>),
        /// not a copy, so state the caster keeps in its own fields is seen by both.
        /// </summary>
        /// <typeparam name="TCaster">The caster type; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMaterials">The surface material lookup; structs are used in place, never boxed.</typeparam>
        /// <typeparam name="TMotion">The surface velocity lookup; structs are used in place, never boxed.</typeparam>
        /// <param name="launch">The state at the start of the sequence.</param>
        /// <param name="settings">Model, step, limits and the bounce fields.</param>
        /// <param name="caster">Sweeps the probe against the world (queries carry times from the start of the sequence).</param>
        /// <param name="materials">The material of each surface, by the caster's surface id.</param>
        /// <param name="motion">The velocity of each surface at a contact.</param>
        /// <param name="contacts">Caller-owned buffer; contacts are written from index 0.</param>
        /// <param name="path">Caller-owned buffer for the path of the centre of mass (may be empty).</param>
        /// <param name="pathCount">Points written.</param>
        /// <param name="pathTruncated">True when the path buffer filled first.</param>
        /// <returns>Why the sequence stopped, how many contacts were written and the casts spent; never throws.</returns>
        public static BounceResult PredictBounces<TCaster, TMaterials, TMotion>(
            in LaunchState launch, in PredictionSettings settings, ref TCaster caster, ref TMaterials materials,
            ref TMotion motion, Span<BounceContact> contacts, Span<Vector2> path, out int pathCount, out bool pathTruncated)
            where TCaster : ISegmentCaster
            where TMaterials : ISurfaceMaterials
            where TMotion : ISurfaceMotion =>
            BounceSolver.Predict(launch, settings, BounceSettings.From(settings), ref caster, ref materials, ref motion,
                contacts, path, out pathCount, out pathTruncated);
    }
}
