using System;
using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // Play mode only: a read-only view of LastPrediction (what FixedUpdate or your scripts last predicted) and TimeToLand.
    // Labels and enum names are GUIContents built once; the numbers are Unity's own disabled fields.
    internal static class LiveReadout
    {
        static readonly GUIContent s_Header = new GUIContent("Live Prediction", "LastPrediction: the latest body prediction (every FixedUpdate, or when a script asks in Manual mode). Read-only.");
        static readonly GUIContent s_Status = new GUIContent("Status", "What the last prediction found (see the status table in the manual).");
        static readonly GUIContent s_TimeToLand = new GUIContent("Time To Land", "Seconds from now until touchdown; Infinity when no landing is predicted, 0 when touching.");
        static readonly GUIContent s_Point = new GUIContent("Point", "Contact point on the surface (world units).");
        static readonly GUIContent s_Normal = new GUIContent("Normal", "Surface normal at the contact, pointing toward the body.");
        static readonly GUIContent s_Surface = new GUIContent("Surface", "Ground, wall or ceiling, judged by Max Ground Angle.");
        static readonly GUIContent s_Step = new GUIContent("Step", "The physics step (1-based, from the predicted state) during which Unity registers the contact: OnCollisionEnter2D comes for it.");
        static readonly GUIContent s_Casts = new GUIContent("Casts Used", "Sweeps the prediction cost, moving-platform sweeps included (its cost inside Unity physics).");
        static readonly GUIContent s_Collider = new GUIContent("Collider", "The collider that will be touched.");
        static readonly GUIContent s_PathPoints = new GUIContent("Path Points", "Points of LastPath, the kept path the gizmo and the arc renderer draw.");
        static readonly GUIContent s_PathTruncated = new GUIContent("Path Cut Short", "The flight needed more than LandingPredictor.MaxPathPoints points: LastPath holds the first ones.");
        static readonly GUIContent s_Unknown = new GUIContent("?");
        static readonly GUIContent[] s_StatusNames = Names(typeof(LandingStatus));
        static readonly GUIContent[] s_SurfaceNames = Names(typeof(SurfaceKind));

        public static void Draw(LandingPredictor predictor)
        {
            LandingPrediction prediction = predictor.LastPrediction;
            EditorGUILayout.Space();
            EditorGUILayout.LabelField(s_Header, EditorStyles.boldLabel);
            using (new EditorGUI.DisabledScope(true))
            {
                EditorGUILayout.LabelField(s_Status, Name(s_StatusNames, (int)prediction.Status));
                EditorGUILayout.FloatField(s_TimeToLand, predictor.TimeToLand);
                EditorGUILayout.Vector2Field(s_Point, prediction.Point);
                EditorGUILayout.Vector2Field(s_Normal, prediction.Normal);
                EditorGUILayout.LabelField(s_Surface, Name(s_SurfaceNames, (int)prediction.Surface));
                EditorGUILayout.IntField(s_Step, prediction.Step);
                EditorGUILayout.IntField(s_Casts, prediction.CastCount);
                EditorGUILayout.ObjectField(s_Collider, prediction.Collider, typeof(Collider2D), true);
                EditorGUILayout.IntField(s_PathPoints, predictor.LastPath.Length);
                EditorGUILayout.Toggle(s_PathTruncated, prediction.PathTruncated);
            }
        }

        static GUIContent Name(GUIContent[] names, int value) => value >= 0 && value < names.Length && names[value] != null ? names[value] : s_Unknown;

        // Indexed by value; "StartedInside" shows as "Started Inside".
        static GUIContent[] Names(Type enumType)
        {
            Array values = Enum.GetValues(enumType);
            int max = 0;
            foreach (object value in values)
                max = Math.Max(max, Convert.ToInt32(value));
            var names = new GUIContent[max + 1];
            foreach (object value in values)
            {
                int index = Convert.ToInt32(value);
                if (index >= 0)
                    names[index] = new GUIContent(Spaced(Enum.GetName(enumType, value)));
            }
            return names;
        }

        static string Spaced(string name)
        {
            var text = new System.Text.StringBuilder(name.Length + 4);
            for (int i = 0; i < name.Length; i++)
            {
                if (i > 0 && char.IsUpper(name[i]))
                    text.Append(' ');
                text.Append(name[i]);
            }
            return text.ToString();
        }
    }
}
