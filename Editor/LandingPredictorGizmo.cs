using System;
using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // The Scene-view gizmo of every LandingPredictor: predicts a hypothetical launch (so no event fires and LastPrediction is
    // untouched) into a reused static buffer and hands it to ArcGizmoPainter.
    //   Play mode, with a non-static Rigidbody2D: the live flight, from the body's position and velocity now.
    //   Edit mode, or no Rigidbody2D: the preview, from the transform's position with Preview Launch Velocity.
    // With Preview Bounces above 0 (and a Rigidbody2D, whose materials decide the bounces) the arc follows the contact sequence
    // as one line and every later contact gets a small disc and its normal; without any contact it is the plain first-contact arc.
    // Nothing allocates per repaint once warm: the shared buffer grows (rarely, GizmoArcBuffer), and a label string is made the
    // first time its text appears (LabelCache).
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
            if (!Application.isPlaying)
                Physics2D.SyncTransforms(); // Edit mode has no simulation step to move dragged platforms into the physics world

            PredictionSettings settings = predictor.Settings;
            Vector3[] arc = GizmoArcBuffer.For(settings);
            Vector2 position = live ? body.position : (Vector2)predictor.transform.position;
            Vector2 velocity = live ? body.GetLinearVelocity() : predictor.PreviewLaunchVelocity;
            if (body != null && predictor.PreviewBounces > 0 && DrawBounces(predictor, settings, position, velocity, selected))
                return;
            predictor.TryPredictLanding(position, velocity, out LandingPrediction prediction, arc, out int count);

            float seconds = prediction.Status == LandingStatus.NoLanding ? SearchedSeconds(settings) : prediction.Time;
            ArcGizmoPainter.Draw(prediction, arc, count, seconds, predictor.transform.position, selected);
        }

        // Returns false (nothing drawn) when the sequence has no contact: the caller then draws the first-contact arc.
        static bool DrawBounces(LandingPredictor predictor, in PredictionSettings settings, Vector2 position, Vector2 velocity, bool selected)
        {
            int contacts = predictor.PreviewBounces + 1;
            Vector3[] arc = GizmoArcBuffer.For(settings, contacts);
            BounceResult result = predictor.PredictBounces(position, velocity, s_Contacts, contacts, arc, out int count);
            if (result.Count == 0)
                return false;
            LandingPrediction first = predictor.GetContactPrediction(s_Contacts[0]);
            ArcGizmoPainter.Draw(first, arc, count, first.Time, predictor.transform.position, selected, false);
            float z = predictor.transform.position.z;
            for (int i = 1; i < result.Count; i++)
                ArcGizmoPainter.DrawBounce(predictor.GetContactPrediction(s_Contacts[i]), z, selected);
            return true;
        }

        // The window a no-landing search covered: EffectiveSteps whole steps, but never past MaxTime.
        static float SearchedSeconds(in PredictionSettings settings) =>
            Math.Min(settings.EffectiveSteps * settings.ActiveStep, settings.MaxTime);
    }
}
