using UnityEditor;
using UnityEngine;

namespace Touchdown.Editor
{
    // The jump-plan preview of a selected LandingPredictor with Preview Jump on: plans from the body's position (the transform's
    // in Edit mode) to Preview Jump Target with the previewed constraint, through the same scene, probe and settings a script's
    // TryPlanJump would use, and hands the plan to JumpPlanPainter. Selected only (or in the selection hierarchy, as the landing
    // gizmo counts it): a plan costs several predictions.
    internal static class JumpPlanGizmo
    {
        [DrawGizmo(GizmoType.Selected | GizmoType.InSelectionHierarchy)]
        static void DrawJumpPlanGizmo(LandingPredictor predictor, GizmoType gizmoType)
        {
            if (!predictor.PreviewJump || !predictor.enabled || !predictor.gameObject.activeInHierarchy)
                return;
            EditModePhysicsSync.SyncOncePerRepaint(); // Edit mode has no simulation step to move dragged platforms into the physics world

            Vector2 launch = LaunchPosition(predictor);
            Vector2 target = launch + predictor.PreviewJumpTarget;
            Vector3[] arc = GizmoArcBuffer.For(predictor.Settings);
            predictor.TryPlanJump(launch, target, predictor.PreviewJumpConstraint, out PlannedJump jump, arc, out int count);
            float z = predictor.transform.position.z;
            JumpPlanPainter.Draw(jump, new Vector3(launch.x, launch.y, z), new Vector3(target.x, target.y, z), arc, count);
        }

        // Where the plan starts: the body's position in Play mode, the transform's in Edit mode (as the landing preview).
        public static Vector2 LaunchPosition(LandingPredictor predictor)
        {
            Rigidbody2D body = predictor.Body;
            return Application.isPlaying && body != null ? body.position : (Vector2)predictor.transform.position;
        }
    }
}
