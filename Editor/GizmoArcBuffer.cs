using System;
using UnityEngine;

namespace Touchdown.Editor
{
    // The arc buffer the gizmos predict and plan into: one static array for every predictor, grown (rarely) when a predictor's
    // step limit needs more points than ever before, and capped so a huge step limit cannot take unbounded memory.
    internal static class GizmoArcBuffer
    {
        const int k_InitialArcPoints = 512;
        const int k_MaxArcPoints = LandingPredictor.MaxPathPoints; // caps the buffer (and the predictor's own path buffer, which grows to match)

        static Vector3[] s_Arc = new Vector3[k_InitialArcPoints];

        // The path holds the launch, one point per step and the contact: EffectiveSteps + 2 points. Through bounces every later
        // flight adds its start and its touch (the steps are shared out of the same limit): 2 more points per contact.
        public static Vector3[] For(in PredictionSettings settings, int contacts = 1)
        {
            if (settings.Validate() != SettingsProblem.None)
                return s_Arc;
            int needed = (int)Math.Min(settings.EffectiveSteps + 2L * Math.Max(1, contacts), k_MaxArcPoints);
            if (needed <= s_Arc.Length)
                return s_Arc;
            int size = s_Arc.Length;
            while (size < needed)
                size *= 2;
            s_Arc = new Vector3[Math.Min(size, k_MaxArcPoints)];
            return s_Arc;
        }
    }
}
