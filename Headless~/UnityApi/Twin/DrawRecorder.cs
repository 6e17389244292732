using System.Collections.Generic;
using UnityEngine;

namespace UnityTwin
{
    /// <summary>Which API produced a <see cref="DrawCall"/>.</summary>
    public enum DrawSource
    {
        /// <summary>Gizmos.DrawLine / DrawLineStrip / DrawLineList (one call per segment).</summary>
        Gizmos,
        /// <summary>Handles.DrawLine / DrawWireDisc.</summary>
        Handles,
        /// <summary>Handles.Label (text at a point).</summary>
        Label,
        /// <summary>Debug.DrawLine.</summary>
        DebugDrawLine,
    }

    /// <summary>One recorded segment (or disc, or label) in world space, with the colour it was drawn in.</summary>
    public readonly struct DrawCall
    {
        /// <summary>Which API drew it.</summary>
        public readonly DrawSource Source;
        /// <summary>Segment start (world), the disc centre, or the label position.</summary>
        public readonly Vector3 From;
        /// <summary>Segment end (world); for a disc, equal to <see cref="From"/>.</summary>
        public readonly Vector3 To;
        /// <summary>Disc radius (world units) or 0.</summary>
        public readonly float Radius;
        /// <summary>The colour (Gizmos.color or Handles.color at the call).</summary>
        public readonly Color Color;
        /// <summary>Label text or null.</summary>
        public readonly string Text;

        internal DrawCall(DrawSource source, Vector3 from, Vector3 to, float radius, Color color, string text)
        {
            Source = source;
            From = from;
            To = to;
            Radius = radius;
            Color = color;
            Text = text;
        }
    }

    /// <summary>Records Gizmos, Handles and Debug.DrawLine calls (already through Gizmos.matrix / Handles.matrix) in order.</summary>
    public static class DrawRecorder
    {
        static readonly List<DrawCall> s_Calls = new List<DrawCall>();

        /// <summary>The recorded calls since the last <see cref="Clear"/>.</summary>
        public static IReadOnlyList<DrawCall> Calls => s_Calls;

        /// <summary>Forgets every call.</summary>
        public static void Clear() => s_Calls.Clear();

        internal static void Line(DrawSource source, Vector3 from, Vector3 to) => Line(source, from, to, Color.white);

        internal static void Line(DrawSource source, Vector3 from, Vector3 to, Color color) =>
            s_Calls.Add(new DrawCall(source, from, to, 0f, color, null));

        internal static void Disc(Vector3 centre, float radius, Color color) =>
            s_Calls.Add(new DrawCall(DrawSource.Handles, centre, centre, radius, color, null));

        internal static void Label(Vector3 position, string text, Color color) =>
            s_Calls.Add(new DrawCall(DrawSource.Label, position, position, 0f, color, text));
    }
}
