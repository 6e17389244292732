using System;
using Touchdown.Display;
using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // Draws one jump plan: the target as a ring with a cross, the planned arc when found, the blocked arc in its own colour with
    // a cross where it is blocked, and a faint straight line to the target when no arc reaches it. Saves and restores
    // Gizmos.color and Handles.color; allocates nothing.
    internal static class JumpPlanPainter
    {
        const float k_TargetSize = 0.12f;   // fraction of HandleUtility.GetHandleSize: constant on screen
        const float k_CrossSize = 0.09f;
        const float k_FaintAlpha = 0.5f;

        public static void Draw(in PlannedJump jump, Vector3 launch, Vector3 target, Vector3[] arc, int count)
        {
            DisplayColor color = ColorFor(jump.Status);
            Color savedGizmos = Gizmos.color;
            Color savedHandles = Handles.color;
            try
            {
                bool hasArc = count >= 2 && jump.Landing.Status != LandingStatus.None;
                Gizmos.color = (jump.Status == JumpPlanStatus.Unreachable ? color.ScaleAlpha(k_FaintAlpha) : color).ToUnity();
                if (hasArc)
                    Gizmos.DrawLineStrip(new ReadOnlySpan<Vector3>(arc, 0, count), false);
                else
                    Gizmos.DrawLine(launch, target);

                if (jump.Status == JumpPlanStatus.Blocked && jump.Landing.Status != LandingStatus.None)
                {
                    Vector2 at = jump.Landing.Point;
                    DrawCross(new Vector3(at.x, at.y, target.z), HandleUtility.GetHandleSize(target) * k_CrossSize);
                }

                Handles.color = JumpPlanPalette.Planned.ToUnity();
                float size = HandleUtility.GetHandleSize(target) * k_TargetSize;
                Handles.DrawWireDisc(target, Vector3.forward, size);
                Gizmos.color = JumpPlanPalette.Planned.ToUnity();
                DrawCross(target, 0.7f * size);
            }
            finally
            {
                Gizmos.color = savedGizmos;
                Handles.color = savedHandles;
            }
        }

        static DisplayColor ColorFor(JumpPlanStatus status)
        {
            switch (status)
            {
                case JumpPlanStatus.Found: return JumpPlanPalette.Planned;
                case JumpPlanStatus.Blocked: return JumpPlanPalette.Blocked;
                case JumpPlanStatus.Unreachable: return GizmoPreferences.Palette.NoLanding;
                default: return GizmoPreferences.Palette.Invalid;
            }
        }

        static void DrawCross(Vector3 centre, float half)
        {
            Gizmos.DrawLine(centre + new Vector3(-half, -half, 0f), centre + new Vector3(half, half, 0f));
            Gizmos.DrawLine(centre + new Vector3(-half, half, 0f), centre + new Vector3(half, -half, 0f));
        }
    }
}
