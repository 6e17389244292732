using System;
using System.Globalization;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Draws one <see cref="LegScene"/> panel: terrain, the fixed-step arc, the rig at each moment before touchdown (fading in with
    /// the IK weight), at touchdown, and at the deepest crouch (dashed), plus the predicted contact and the placed feet.
    /// The touchdown frame's feet and ankles carry their world coordinates in <c>data-x</c>/<c>data-y</c> (round-trip floats).
    /// </summary>
    internal static class LegsPainter
    {
        public const double Width = 500;
        public const double Height = 650;
        const double k_PlotLeft = 52, k_PlotTop = 66, k_PlotWidth = 430, k_PlotHeight = 500;

        const string k_Front = "#173a78", k_Back = "#7f9cc9", k_Body = "#2e61b8", k_Accent = "#e07000", k_Crouch = "#c0392b";

        public static void Paint(Svg svg, LegScene scene, double x, double y, int id)
        {
            svg.Raw("<g transform=\"translate(" + Svg.N(x) + "," + Svg.N(y) + ")\" class=\"panel\">");
            svg.Rect(0.5, 0.5, Width - 1, Height - 1, "fill=\"#fff\" stroke=\"#d0d0d0\"");
            ScenarioEntry entry = scene.Entry;
            svg.Text(16, 26, entry.Name ?? "scenarios[" + entry.Index + "]", "class=\"title\"");
            if (!entry.IsValid)
            {
                svg.Text(16, 50, "rejected: " + entry.Error, "class=\"small\" fill=\"#b00020\"");
                svg.Raw("</g>");
                return;
            }
            svg.Text(16, 46, Subtitle(scene), "class=\"small\" fill=\"#555\"");
            var view = new Viewport(Frame(scene), k_PlotLeft, k_PlotTop, k_PlotWidth, k_PlotHeight);
            string clip = "legs" + id;
            svg.Raw("<clipPath id=\"" + clip + "\"><rect x=\"" + Svg.N(k_PlotLeft) + "\" y=\"" + Svg.N(k_PlotTop) + "\" width=\""
                + Svg.N(k_PlotWidth) + "\" height=\"" + Svg.N(k_PlotHeight) + "\"/></clipPath>");
            svg.Rect(k_PlotLeft, k_PlotTop, k_PlotWidth, k_PlotHeight, "fill=\"#fbfbfd\"");
            GridPainter.Paint(svg, view);
            svg.Raw("<g clip-path=\"url(#" + clip + ")\">");
            TerrainPainter.Paint(svg, view, entry.Scenario, new System.Collections.Generic.Dictionary<int, System.Collections.Generic.List<float>>());
            Arc(svg, view, scene.Run);
            int count = scene.Frames.Count;
            for (int i = 0; i < count; i++)
                Figure(svg, view, scene, scene.Frames[i], i, i == count - 1);
            if (scene.Crouch != null && scene.Crouch.Crouch > 0f)
                Skeleton(svg, view, scene.Crouch);
            if (scene.Touchdown != null)
                Contact(svg, view, scene, scene.Note == null);
            svg.Raw("</g>");
            svg.Rect(k_PlotLeft, k_PlotTop, k_PlotWidth, k_PlotHeight, "fill=\"none\" stroke=\"#888\"");
            Legend(svg, scene, k_PlotTop + k_PlotHeight + 42);
            svg.Raw("</g>");
        }

        static string Subtitle(LegScene scene)
        {
            Scenario s = scene.Entry.Scenario;
            string text = "launch " + Svg.Pair(s.Body.Position, 2) + " m, v " + Svg.Pair(s.Body.Velocity, 2) + " m/s";
            return scene.Run != null && scene.Run.Hit ? text + " \u00b7 lands at t = " + Svg.Label(scene.Run.Result.Time, 3) + " s" : text;
        }

        /// <summary>The world window: every drawn figure and the contact, with a margin, and the terrain near them.</summary>
        static WorldBox Frame(LegScene scene)
        {
            WorldBox focus = WorldBox.Empty;
            foreach (LegFrame f in scene.Frames)
            {
                focus.Include(f.Sole);
                focus.Include(f.BodyCentre);
                focus.Include(f.Sole + f.Up * (LegRig.HeadAboveSole + LegRig.HeadRadius));
                focus.Include(f.Front.Foot.Position);
                focus.Include(f.Back.Foot.Position);
            }
            if (scene.Run != null && scene.Run.Hit)
                focus.Include(scene.Run.Result.Point);
            if (scene.Frames.Count == 0 && scene.Run != null)
                for (int i = 0; i < scene.Run.PathCount; i++) focus.Include(scene.Run.Path[i]);
            if (focus.IsEmpty && scene.Run == null)
                focus.Include(scene.Entry.Scenario.Body.Position);
            double size = Math.Max(Math.Max(focus.Width, focus.Height), 1.5);
            WorldBox view = focus.Grown(0.06 * size + 0.2);
            view.Include(TerrainPainter.Bounds(scene.Entry.Scenario).Intersect(focus.Grown(0.3 * size)));
            return view;
        }

        static void Arc(Svg svg, Viewport view, ModelRun run)
        {
            if (run == null || run.PathCount < 2) return;
            var pixels = new Vector2[run.PathCount];
            for (int i = 0; i < run.PathCount; i++) pixels[i] = view.ToPixel(run.Path[i]);
            svg.Poly(pixels, pixels.Length, false, "fill=\"none\" stroke=\"#9db3d6\" stroke-width=\"1.5\" stroke-dasharray=\"5 4\"");
            for (int i = 0; i < pixels.Length - 1; i++) svg.Circle(pixels[i], 1.6, "fill=\"#9db3d6\"");
        }

        /// <summary>
        /// The sample's figure. At touchdown: filled torso and head, thick legs (back leg behind the body, front leg in front) and
        /// soles, as the sample draws them. Earlier moments: a thin skeleton in a colour that darkens toward touchdown, so the
        /// stacked poses stay readable.
        /// </summary>
        static void Figure(Svg svg, Viewport view, LegScene scene, LegFrame f, int index, bool touchdown)
        {
            Vector2 head = f.Sole + f.Up * (LegRig.HeadAboveSole - f.Lowering);
            Vector2 torso = f.Sole + f.Up * (LegRig.TorsoAboveSole - f.Lowering);
            if (touchdown)
            {
                svg.Raw("<g class=\"frame touchdown\">");
                ArcPainter.Body(svg, view, scene.Entry.Scenario.Body.Shape, f.BodyCentre,
                    "fill=\"none\" stroke=\"#888\" stroke-width=\"1\" stroke-dasharray=\"3 3\"");
                Leg(svg, view, f.Back, k_Back, 0.09 * view.Scale, scene.Facing, "back");
                Capsule(svg, view, torso, new Vector2(LegRig.TorsoWidth, LegRig.TorsoHeight), "fill=\"" + k_Body + "\"");
                svg.Circle(view.ToPixel(head), LegRig.HeadRadius * view.Scale, "fill=\"" + k_Body + "\"");
                Leg(svg, view, f.Front, k_Front, 0.09 * view.Scale, scene.Facing, "front");
                svg.Raw("</g>");
            }
            else
            {
                string color = GhostColor(index, scene.Frames.Count - 1);
                string outline = "fill=\"#fff\" fill-opacity=\"0.55\" stroke=\"" + color + "\" stroke-width=\"1.4\"";
                svg.Raw("<g class=\"frame\">");
                Capsule(svg, view, torso, new Vector2(LegRig.TorsoWidth, LegRig.TorsoHeight), outline);
                svg.Circle(view.ToPixel(head), LegRig.HeadRadius * view.Scale, outline);
                svg.Raw("<g opacity=\"0.5\">");
                Leg(svg, view, f.Back, color, 2.6, scene.Facing, null);
                svg.Raw("</g>");
                Leg(svg, view, f.Front, color, 2.6, scene.Facing, null);
                svg.Raw("</g>");
            }
            // Labels sit behind the head (the side the body comes from), in the frame's colour.
            Vector2 at = view.ToPixel(head) + new Vector2((float)(-scene.Facing * (LegRig.HeadRadius * view.Scale + 5)), 4);
            string text = (touchdown ? "touchdown" : "\u2212" + Svg.Label(f.TimeToLand, 2) + " s") + ", w " + Svg.Label(f.Weight, touchdown && f.Weight == 1f ? 0 : 2);
            float textWidth = text.Length * 6.4f; // bold 11.5 px
            at.X = scene.Facing > 0 ? Math.Max(at.X, (float)view.Left + textWidth + 4) : Math.Min(at.X, (float)(view.Left + view.Width) - textWidth - 4);
            string fill = touchdown ? "#222" : GhostColor(index, scene.Frames.Count - 1);
            svg.Text(at.X, at.Y, text, "class=\"halo small bold\" text-anchor=\"" + (scene.Facing > 0 ? "end" : "start") + "\" fill=\"" + fill + "\"");
        }

        // Light to dark toward touchdown: the earliest moment takes the first colour, the last one before touchdown the last.
        static readonly string[] s_Ghosts = { "#b6c3dc", "#98aad0", "#7b91c2", "#5f79b1", "#46639f" };

        static string GhostColor(int index, int ghosts) =>
            s_Ghosts[(int)Math.Round((double)index / Math.Max(1, ghosts - 1) * (s_Ghosts.Length - 1))];

        static void Leg(Svg svg, Viewport view, LegPose leg, string color, double width, float facing, string tag)
        {
            var pixels = new[] { view.ToPixel(leg.Ik.Root), view.ToPixel(leg.Ik.Joint), view.ToPixel(leg.Ik.End) };
            svg.Poly(pixels, 3, false, "fill=\"none\" stroke=\"" + color + "\" stroke-width=\"" + Svg.N(width)
                + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"");
            // The sole: a third behind the ankle, two thirds ahead (toward the facing side), AnkleHeight below it along the sole normal.
            var along = new Vector2(leg.SoleNormal.Y, -leg.SoleNormal.X) * facing;
            Vector2 sole = leg.Ik.End - leg.SoleNormal * LegRig.AnkleHeight;
            svg.Line(view.ToPixel(sole - along * 0.087f), view.ToPixel(sole + along * 0.173f), "stroke=\"" + color + "\" stroke-width=\""
                + Svg.N(Math.Min(width, 0.06 * view.Scale)) + "\" stroke-linecap=\"round\"");
            if (tag != null)
                svg.Circle(view.ToPixel(leg.Ik.End), 1.8, "class=\"ankle\" data-leg=\"" + tag + "\"" + Data(leg.Ik.End) + " fill=\"#fff\"");
        }

        /// <summary>The deepest crouch: hips lowered, feet planted, drawn as a dashed skeleton over the touchdown pose.</summary>
        static void Skeleton(Svg svg, Viewport view, LegFrame f)
        {
            string stroke = "fill=\"none\" stroke=\"" + k_Crouch + "\" stroke-width=\"1.6\" stroke-dasharray=\"4 3\" stroke-linejoin=\"round\"";
            foreach (LegPose leg in new[] { f.Back, f.Front })
                svg.Poly(new[] { view.ToPixel(leg.Ik.Root), view.ToPixel(leg.Ik.Joint), view.ToPixel(leg.Ik.End) }, 3, false, stroke);
            Capsule(svg, view, f.Sole + f.Up * (LegRig.TorsoAboveSole - f.Lowering), new Vector2(LegRig.TorsoWidth, LegRig.TorsoHeight), stroke);
        }

        /// <summary>The predicted contact (ring and normal) and the two feet the core placed (filled dots, with their normals).</summary>
        static void Contact(Svg svg, Viewport view, LegScene scene, bool feet)
        {
            LandingResult r = scene.Run.Result;
            Vector2 p = view.ToPixel(r.Point);
            svg.Arrow(p, p + Viewport.Direction(r.Normal) * 30f, k_Accent, 1.4);
            svg.Circle(p, 5, "fill=\"none\" stroke=\"" + k_Accent + "\" stroke-width=\"1.8\"");
            if (!feet)
                return;
            Foot(svg, view, scene.Touchdown.Front, "front");
            Foot(svg, view, scene.Touchdown.Back, "back");
            foreach (LegPose leg in new[] { scene.Touchdown.Front, scene.Touchdown.Back })
                if (leg.Ik.Status == Touchdown.Samples.LandingLegs.Animation.TwoBoneIkStatus.TooFar) OutOfReach(svg, view, leg);
        }

        /// <summary>A leg that cannot reach its target: a dotted line from the ankle to where it was sent, with the gap in metres.</summary>
        static void OutOfReach(Svg svg, Viewport view, LegPose leg)
        {
            Vector2 ankle = view.ToPixel(leg.Ik.End), target = view.ToPixel(leg.Target);
            if (Vector2.Distance(ankle, target) < 3f) return;
            svg.Line(ankle, target, "stroke=\"" + k_Accent + "\" stroke-width=\"1.3\" stroke-dasharray=\"2 2\"");
            Vector2 at = (ankle + target) / 2 + new Vector2(8, 4);
            svg.Text(at.X, at.Y, "out of reach by " + Svg.Label(Vector2.Distance(leg.Ik.End, leg.Target), 2) + " m",
                "class=\"halo small\" fill=\"" + k_Accent + "\"");
        }

        static void Foot(Svg svg, Viewport view, LegPose leg, string which)
        {
            Vector2 foot = view.ToPixel(leg.Foot.Position);
            svg.Line(foot, foot + Viewport.Direction(leg.Foot.Normal) * 14f, "stroke=\"" + k_Accent + "\" stroke-width=\"1.2\"");
            svg.Circle(foot, 3.4, "class=\"foot-target\" data-leg=\"" + which + "\"" + Data(leg.Foot.Position)
                + " data-hit=\"" + (leg.Foot.HitSurface ? "true" : "false") + "\" fill=\"" + k_Accent + "\"");
        }

        /// <summary>Two short lines under the plot: how each leg ended up at touchdown, the impact and the crouch (or why nothing reaches).</summary>
        static void Legend(Svg svg, LegScene scene, double top)
        {
            var rows = new System.Collections.Generic.List<string>();
            if (scene.Note != null)
                rows.Add(scene.Note);
            LegFrame t = scene.Touchdown;
            if (t != null && scene.Note == null)
            {
                rows.Add("At touchdown: front leg " + Reach(t.Front) + ", back leg " + Reach(t.Back) + ".");
                string crouch = scene.Crouch != null && scene.Crouch.Crouch > 0f ? ", crouch " + Svg.Label(scene.Crouch.Crouch, 2) + " m" : "";
                string drop = t.HipDrop >= 0.005f ? ", hip drop " + Svg.Label(t.HipDrop, 2) + " m" : "";
                rows.Add("Impact " + Svg.Label(t.Feet.NormalImpactSpeed, 2) + " m/s into the surface" + crouch + drop + ".");
            }
            for (int i = 0; i < rows.Count; i++)
                svg.Text(20, top + 18 * i, rows[i], "class=\"legend\"");
        }

        static string Reach(LegPose leg) =>
            leg.Ik.Status == Touchdown.Samples.LandingLegs.Animation.TwoBoneIkStatus.Reached ? "planted"
            : leg.Ik.Status == Touchdown.Samples.LandingLegs.Animation.TwoBoneIkStatus.TooFar ? "at full stretch" : "folded";

        static void Capsule(Svg svg, Viewport view, Vector2 centre, Vector2 size, string attributes)
        {
            Vector2 c = view.ToPixel(centre);
            double w = size.X * view.Scale, h = size.Y * view.Scale;
            svg.Rect(c.X - w / 2, c.Y - h / 2, w, h, "rx=\"" + Svg.N(Math.Min(w, h) / 2) + "\" " + attributes);
        }

        static string Data(Vector2 world) =>
            " data-x=\"" + world.X.ToString("R", CultureInfo.InvariantCulture) + "\" data-y=\"" + world.Y.ToString("R", CultureInfo.InvariantCulture) + "\"";
    }
}
