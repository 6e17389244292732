using System;
using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// One scenario prepared for <c>legs</c>: the fixed-step prediction, then the sample rig posed a few moments before the
    /// predicted touchdown (the weight rising), at touchdown, and at the deepest point of the crouch that follows.
    /// </summary>
    internal sealed class LegScene
    {
        /// <summary>Steepest contact the rig reaches for (degrees from up), as the sample's LandingLegRig (Max Reach Angle).</summary>
        public const float MaxReachAngle = 60f;

        public ScenarioEntry Entry;
        public ModelRun Run;

        /// <summary>The moments before touchdown, earliest first, then touchdown itself (last). Empty without a landing.</summary>
        public List<LegFrame> Frames = new List<LegFrame>();

        /// <summary>The deepest crouch after touchdown; null without a landing.</summary>
        public LegFrame Crouch;

        /// <summary>+1 when the body travels toward +X at touchdown, else −1 (the knees point that way).</summary>
        public float Facing = 1f;

        /// <summary>Why no legs reach, or null.</summary>
        public string Note;

        public LegFrame Touchdown => Frames.Count > 0 ? Frames[Frames.Count - 1] : null;

        /// <summary>Predicts <paramref name="entry"/> with the fixed-step model and poses the rig; a rejected entry gets no run.</summary>
        public static LegScene Compute(ScenarioEntry entry, int framesBefore)
        {
            var scene = new LegScene { Entry = entry };
            if (!entry.IsValid)
                return scene;
            Scenario s = entry.Scenario;
            scene.Run = PredictionRunner.Run(entry, MotionModel.FixedStep, default);
            LandingResult result = scene.Run.Result;
            if (result.Status != LandingStatus.Landed)
            {
                scene.Note = "no landing (" + Names.Of(result.Status) + "): the legs keep the air pose";
                return scene;
            }
            bool reach = result.SurfaceAngle <= MaxReachAngle;
            if (!reach)
                scene.Note = "contact at " + Svg.Label(result.SurfaceAngle, 0) + "\u00b0, steeper than " + Svg.Label(MaxReachAngle, 0)
                    + "\u00b0: the legs keep the air pose";
            scene.Facing = result.ImpactVelocity.X >= 0f ? 1f : -1f;
            Vector2 gravity = s.Gravity * s.Body.GravityScale;
            Vector2 offset = FigureOffset(s.Body.Shape, result.Normal, gravity);
            float lead = LegRig.Settings.LeadTime;
            for (int k = framesBefore; k >= 0; k--)
            {
                float before = framesBefore == 0 ? 0f : lead * k / framesBefore;
                float t = Math.Max(0f, result.Time - before);
                scene.Frames.Add(Pose(entry, result, gravity, scene.BodyAt(t), offset, result.Time - t, scene.Facing, 0f, reach));
            }
            float depth = reach ? LegRig.Settings.CrouchPeakDepth(scene.Touchdown.Feet.NormalImpactSpeed) : 0f;
            scene.Crouch = Pose(entry, result, gravity, result.CenterOfMass, offset, 0f, scene.Facing, depth, reach);
            return scene;
        }

        static LegFrame Pose(ScenarioEntry entry, in LandingResult result, Vector2 gravity, Vector2 centre, Vector2 offset,
            float timeToLand, float facing, float crouch, bool reach)
        {
            LegFrame frame = LegRig.Pose(entry.World.Static, result, gravity, centre + offset, LegRig.FigureHalfHeight, timeToLand, facing, crouch, reach);
            frame.BodyCentre = centre;
            return frame;
        }

        /// <summary>
        /// Where the rig's figure (the sample's 0.5 × 1.6 m character) sits relative to the scenario's body centre so that it
        /// touches the contact from the same side as the body does: the two shapes' support distances along the contact normal n
        /// (half extent projected on n) differ by s_figure(n) − s_body(n), and the figure's centre moves that far along n. On
        /// ground (n = up) this puts the figure's soles on the body's lowest point; at a ceiling its head meets the ceiling, at a
        /// wall its side meets the wall. The body's half extents are taken along the world axes (its shapes are axis-aligned).
        /// </summary>
        static Vector2 FigureOffset(ProbeShape shape, Vector2 normal, Vector2 gravity)
        {
            Vector2 up = gravity.LengthSquared() > 0f ? -Vector2.Normalize(gravity) : Vector2.UnitY;
            var side = new Vector2(up.Y, -up.X);
            float figure = LegRig.FigureHalfWidth * Math.Abs(Vector2.Dot(normal, side)) + LegRig.FigureHalfHeight * Math.Abs(Vector2.Dot(normal, up));
            Vector2 half = ArcPainter.HalfExtents(shape);
            float body = shape.Kind == CastShape.Circle ? shape.Radius : half.X * Math.Abs(normal.X) + half.Y * Math.Abs(normal.Y);
            return normal * (figure - body);
        }

        /// <summary>
        /// The body centre <paramref name="t"/> seconds after launch. The fixed-step body moves in a straight line during each
        /// step, so interpolating between the path's step positions (and the contact, last) is exact.
        /// </summary>
        Vector2 BodyAt(float t)
        {
            LandingResult r = Run.Result;
            float h = Run.Step;
            int last = Run.PathCount - 1; // the contact position; steps 0 .. last − 1 before it
            if (last < 1 || t >= r.Time)
                return r.CenterOfMass;
            int i = Math.Min((int)(t / h), last - 1);
            float segmentEnd = i + 1 == last ? r.Time : (i + 1) * h;
            float f = (t - i * h) / (segmentEnd - i * h);
            return Vector2.Lerp(Run.Path[i], Run.Path[i + 1], Math.Clamp(f, 0f, 1f));
        }
    }
}
