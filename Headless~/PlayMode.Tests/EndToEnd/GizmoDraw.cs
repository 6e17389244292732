using System.Collections.Generic;
using System.Reflection;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>Calls the package's Scene-view gizmo (Touchdown.Editor's [DrawGizmo] method for LandingPredictor) as Unity does.</summary>
    public static class GizmoDraw
    {
        /// <summary>The draw calls the gizmo makes for <paramref name="predictor"/>, selected.</summary>
        public static List<DrawCall> Selected(LandingPredictor predictor) =>
            Draw(predictor, UnityEditor.GizmoType.Selected | UnityEditor.GizmoType.Active);

        /// <summary>The draw calls the gizmo makes for <paramref name="predictor"/>, not selected.</summary>
        public static List<DrawCall> Unselected(LandingPredictor predictor) =>
            Draw(predictor, UnityEditor.GizmoType.NonSelected);

        static List<DrawCall> Draw(LandingPredictor predictor, UnityEditor.GizmoType gizmoType)
        {
            System.Type gizmo = Assembly.Load("Touchdown.Editor").GetType("Touchdown.Editor.LandingPredictorGizmo", true);
            MethodInfo method = null;
            foreach (MethodInfo m in gizmo.GetMethods(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public))
            {
                if (m.GetCustomAttributes(typeof(UnityEditor.DrawGizmo), false).Length > 0)
                    method = m;
            }
            return EditorCalls.DrawGizmo(method, predictor, (int)gizmoType);
        }
    }
}
