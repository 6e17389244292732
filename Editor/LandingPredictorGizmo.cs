using System;
using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // The Scene-view gizmo of every LandingPredictor.
    //   Play mode, when the predictor has predicted in this physics step (LandingPredictor.HasCurrentPath): its LastPrediction and
    //     LastPath, for selected and unselected predictors alike; nothing is predicted again.
    //   Otherwise only a selected predictor draws, and predicts a hypothetical launch (no event fires, LastPrediction is
    //     untouched) into a reused static buffer: in Play mode the live flight from the body's position and velocity now; in
    //     Edit mode, or without a Rigidbody2D, the preview from the transform's position with Preview Launch Velocity, after
    //     syncing transforms (once per repaint, EditModePhysicsSync).
    // With Preview Bounces above 0 (and a Rigidbody2D, whose materials decide the bounces) a selected predictor's arc follows the
    // contact sequence as one line and every later contact gets a small disc and its normal; without any contact it is the
    // plain first-contact arc. Nothing allocates per repaint once warm: the shared buffer grows (rarely, GizmoArcBuffer), and a
    // label string is made the first time its text appears (LabelCache).
    internal static class LandingPredictorGizmo
    {
        static readonly BounceContact[] s_Contacts = new BounceContact[LandingPredictor.MaxDrawnBounces + 1];

        [DrawGizmo(GizmoType.Selected | GizmoType.NonSelected | GizmoType.Pickable)]
        static void DrawLandingGizmo(LandingPredictor predictor, GizmoType gizmoType)
        {
            bool selected = (gizmoType & (GizmoType.Selected | GizmoType.InSelectionHierarchy)) != 0;
            if (!selected && GizmoPreferences.DrawOnlyWhenSelected)
                return;
            if (!predictor.enabled || !predictor.gameObject.activeInHierarchy)
                return;

            Rigidbody2D body = predictor.Body;
            bool live = Application.isPlaying && body != null;
            if (live && body.bodyType == RigidbodyType2D.Static)
                return; // a static body never flies: nothing to show
            PredictionSettings settings = predictor.Settings;
            if (live && predictor.HasCurrentPath && (predictor.PreviewBounces == 0 || !selected))
            {
                DrawPrediction(predictor, predictor.LastPrediction, predictor.LastPath, settings, selected);
                return;
            }
            if (!selected)
                return; // predicting costs casts: only for the selection

            EditModePhysicsSync.SyncOncePerRepaint();
            Vector3[] arc = GizmoArcBuffer.For(settings);
            Vector2 position = live ? body.position : (Vector2)predictor.transform.position;
            Vector2 velocity = live ? body.GetLinearVelocity() : predictor.PreviewLaunchVelocity;
            if (body != null && predictor.PreviewBounces > 0 && DrawBounces(predictor, settings, position, velocity))
                return;
            predictor.TryPredictLanding(position, velocity, out LandingPrediction prediction, arc, out int count);
            DrawPrediction(predictor, prediction, new ReadOnlySpan<Vector3>(arc, 0, count), settings, selected);
        }

        static void DrawPrediction(LandingPredictor predictor, in LandingPrediction prediction, ReadOnlySpan<Vector3> path,
            in PredictionSettings settings, bool selected)
        {
            float seconds = prediction.Status == LandingStatus.NoLanding ? SearchedSeconds(settings) : prediction.Time;
            ArcGizmoPainter.Draw(prediction, path, seconds, predictor.transform.position, selected);
        }

        // Returns false (nothing drawn) when the sequence has no contact: the caller then draws the first-contact arc.
        static bool DrawBounces(LandingPredictor predictor, in PredictionSettings settings, Vector2 position, Vector2 velocity)
        {
            int contacts = predictor.PreviewBounces + 1;
            Vector3[] arc = GizmoArcBuffer.For(settings, contacts);
            BounceResult result = predictor.PredictBounces(position, velocity, s_Contacts, contacts, arc, out int count);
            if (result.Count == 0)
                return false;
            LandingPrediction first = predictor.GetContactPrediction(s_Contacts[0]);
            ArcGizmoPainter.Draw(first, new ReadOnlySpan<Vector3>(arc, 0, count), first.Time, predictor.transform.position, true, false);
            float z = predictor.transform.position.z;
            for (int i = 1; i < result.Count; i++)
                ArcGizmoPainter.DrawBounce(predictor.GetContactPrediction(s_Contacts[i]), z, true);
            return true;
        }

        // The window a no-landing search covered: EffectiveSteps whole steps, but never past MaxTime.
        static float SearchedSeconds(in PredictionSettings settings) =>
            Math.Min(settings.EffectiveSteps * settings.ActiveStep, settings.MaxTime);
    }
}
