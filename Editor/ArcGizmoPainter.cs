using System;
using Touchdown.Display;
using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // Draws one predicted arc: the path as a line strip coloured by outcome (a no-landing arc in strips that fade out), a ring at
    // the launch, and at a contact a disc lying on the surface, the normal as an arrow and a faint line up to where the body is
    // then; the label only during Repaint. Through bounces (DrawBounce) each later contact gets a smaller disc and its normal. Saves and restores Gizmos.color/matrix and Handles.color; allocates nothing once a
    // label text has been shown before (LabelCache keeps up to 4096 texts).
    internal static class ArcGizmoPainter
    {
        const int k_PadPoints = 32;
        const float k_PadFlatten = 0.3f;          // the disc's outline seen slightly from above (MarkerGeometry.PadPoint)
        const float k_MarkerSize = 0.2f;          // marker radius as a fraction of HandleUtility.GetHandleSize (constant on screen)
        const float k_LaunchRingSize = 0.06f;
        const float k_UnselectedAlpha = 0.45f;    // unselected predictors are drawn dimmer
        const float k_ConnectorAlpha = 0.4f;
        const float k_LabelOffset = 2.2f;         // label distance from the contact along the normal, in marker radii
        const float k_BounceMarkerSize = 0.6f;    // a bounce's disc relative to the first contact's marker

        static readonly Vector3[] s_Pad = BuildPad();
        // Unit normal arrow in the marker frame (+Y = normal): the shaft and two barbs, as line pairs for DrawLineList.
        static readonly Vector3[] s_Arrow =
        {
            new Vector3(0f, 0f, 0f), new Vector3(0f, 1.6f, 0f),
            new Vector3(0f, 1.6f, 0f), new Vector3(-0.3f, 1.25f, 0f),
            new Vector3(0f, 1.6f, 0f), new Vector3(0.3f, 1.25f, 0f),
        };
        static readonly LabelCache s_Labels = new LabelCache();
        static GUIStyle s_LabelStyle;

        // bridgeCutPath: when the prediction's path was cut short (PathTruncated) a faint line bridges its end to the contact
        // (false through bounces, where the path holds later flights after the first contact).
        public static void Draw(in LandingPrediction prediction, ReadOnlySpan<Vector3> arc, float labelSeconds, Vector3 origin, bool selected,
            bool bridgeCutPath = true)
        {
            int count = arc.Length;
            ArcOutcome outcome = ArcOutcomes.From(prediction.Status, prediction.Surface);
            if (outcome == ArcOutcome.None)
                return;
            ArcPalette palette = GizmoPreferences.Palette;
            float alpha = selected ? 1f : k_UnselectedAlpha;
            DisplayColor color = palette.ColorFor(outcome).ScaleAlpha(alpha);

            Color savedGizmosColor = Gizmos.color;
            Matrix4x4 savedGizmosMatrix = Gizmos.matrix;
            Color savedHandlesColor = Handles.color;
            try
            {
                Gizmos.matrix = Matrix4x4.identity;
                DrawPath(palette, outcome, arc, alpha);
                Vector3 labelAt = count > 0 ? arc[count - 1] : origin;
                if (count > 0)
                {
                    Handles.color = color.ToUnity();
                    Handles.DrawWireDisc(arc[0], Vector3.forward, HandleUtility.GetHandleSize(arc[0]) * k_LaunchRingSize);
                }
                if (ArcOutcomes.HasContact(outcome))
                    labelAt = DrawMarker(prediction, arc, bridgeCutPath && prediction.PathTruncated, color, labelAt.z);
                if (selected && GizmoPreferences.ShowLabel)
                    DrawLabel(prediction, labelSeconds, labelAt, color);
            }
            finally
            {
                Gizmos.color = savedGizmosColor;
                Gizmos.matrix = savedGizmosMatrix;
                Handles.color = savedHandlesColor;
            }
        }

        static void DrawPath(in ArcPalette palette, ArcOutcome outcome, ReadOnlySpan<Vector3> arc, float alpha)
        {
            int count = arc.Length;
            if (count < 2)
                return;
            int chunks = outcome == ArcOutcome.NoLanding ? ArcPalette.FadeChunks : 1;
            for (int chunk = 0; chunk < chunks; chunk++)
            {
                ArcPolyline.Chunk(chunk, chunks, count, out int start, out int length);
                if (length < 2)
                    continue;
                Gizmos.color = palette.ChunkColor(outcome, chunk, chunks).ScaleAlpha(alpha).ToUnity();
                Gizmos.DrawLineStrip(arc.Slice(start, length), false);
            }
        }

        // Returns where the label goes: just off the surface, along the normal.
        static Vector3 DrawMarker(in LandingPrediction prediction, ReadOnlySpan<Vector3> arc, bool bridge, DisplayColor color, float z)
        {
            Vector2 point2 = prediction.Point;
            Vector2 normal = prediction.Normal;
            Vector2 body2 = prediction.BodyPosition;
            var point = new Vector3(point2.x, point2.y, z);
            var body = new Vector3(body2.x, body2.y, z);

            Gizmos.color = color.ScaleAlpha(k_ConnectorAlpha).ToUnity();
            if (bridge && arc.Length > 0)
                Gizmos.DrawLine(arc[arc.Length - 1], body); // the buffer cut the path short: bridge the rest
            Gizmos.DrawLine(body, point);

            float size = DrawPad(point, prediction.Result.Normal, color, 1f);
            return point + new Vector3(normal.x, normal.y, 0f) * (size * k_LabelOffset);
        }

        // A later contact of a bounce sequence: a small disc on the surface at its point and the normal, in its outcome's colour.
        public static void DrawBounce(in LandingPrediction contact, float z, bool selected)
        {
            ArcOutcome outcome = ArcOutcomes.From(contact.Status, contact.Surface);
            if (!ArcOutcomes.HasContact(outcome))
                return;
            DisplayColor color = GizmoPreferences.Palette.ColorFor(outcome).ScaleAlpha(selected ? 1f : k_UnselectedAlpha);
            Color savedGizmosColor = Gizmos.color;
            Matrix4x4 savedGizmosMatrix = Gizmos.matrix;
            try
            {
                Vector2 point2 = contact.Point;
                var point = new Vector3(point2.x, point2.y, z);
                DrawPad(point, contact.Result.Normal, color, k_BounceMarkerSize);
            }
            finally
            {
                Gizmos.color = savedGizmosColor;
                Gizmos.matrix = savedGizmosMatrix;
            }
        }

        // The disc lying on the surface and the normal arrow at point, relative size scale; returns the marker radius.
        static float DrawPad(Vector3 point, System.Numerics.Vector2 normal, DisplayColor color, float scale)
        {
            float size = HandleUtility.GetHandleSize(point) * k_MarkerSize * GizmoPreferences.MarkerScale * scale;
            Gizmos.color = color.ToUnity();
            float angle = MarkerGeometry.UpAngleDegrees(normal);
            Gizmos.matrix = Matrix4x4.TRS(point, Quaternion.Euler(0f, 0f, angle), new Vector3(size, size, size));
            Gizmos.DrawLineStrip(s_Pad, true);
            Gizmos.DrawLineList(s_Arrow);
            Gizmos.matrix = Matrix4x4.identity;
            return size;
        }

        static void DrawLabel(in LandingPrediction prediction, float seconds, Vector3 position, DisplayColor color)
        {
            Event current = Event.current;
            if (current == null || current.type != EventType.Repaint)
                return;
            string text = s_Labels.Get(prediction.Status, prediction.Surface, seconds, prediction.Step);
            if (text.Length == 0)
                return;
            if (s_LabelStyle == null)
                s_LabelStyle = new GUIStyle(EditorStyles.boldLabel); // once; EditorStyles is valid here (inside the Scene view's OnGUI)
            s_LabelStyle.normal.textColor = color.WithAlpha(1f).ToUnity();
            Handles.Label(position, text, s_LabelStyle);
        }

        static Vector3[] BuildPad()
        {
            var pad = new Vector3[k_PadPoints];
            for (int i = 0; i < k_PadPoints; i++)
            {
                System.Numerics.Vector2 p = MarkerGeometry.PadPoint(i, k_PadPoints, k_PadFlatten);
                pad[i] = new Vector3(p.X, p.Y, 0f);
            }
            return pad;
        }
    }
}
