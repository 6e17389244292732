using System.Collections.Generic;
using System.Reflection;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The landing gizmo and the jump-plan gizmo agree on "selected": a predictor inside the selection hierarchy (a parent selected)
    /// gets the landing preview and, with Preview Jump on, the jump plan too. Unity calls a [DrawGizmo] method when its
    /// drawOptions name the object's state (NonSelected covers an object in the selection hierarchy that is not itself selected).
    /// </summary>
    public sealed class GizmoSelectionTests : PhysicsWorldFixture
    {
        static MethodInfo GizmoMethod(string type, out GizmoType options)
        {
            System.Type gizmo = Assembly.Load("Touchdown.Editor").GetType("Touchdown.Editor." + type, true);
            foreach (MethodInfo m in gizmo.GetMethods(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public))
            {
                object[] attributes = m.GetCustomAttributes(typeof(DrawGizmo), false);
                if (attributes.Length > 0)
                {
                    options = ((DrawGizmo)attributes[0]).drawOptions;
                    return m;
                }
            }
            throw new System.InvalidOperationException(type + " has no [DrawGizmo] method");
        }

        // Whether Unity calls a method with these drawOptions for an object in this state.
        static bool UnityCalls(GizmoType options, GizmoType state)
        {
            if ((state & (GizmoType.InSelectionHierarchy | GizmoType.NotInSelectionHierarchy)) != 0 && (state & GizmoType.Selected) == 0)
                state |= GizmoType.NonSelected;
            return (options & state) != 0;
        }

        [Test]
        public void InSelectionHierarchy_DrawsTheLandingPreviewAndTheJumpPlan()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            AddCircle(predictor, 0.25f);
            predictor.PreviewJump = true;
            predictor.PreviewJumpTarget = new Vector2(3f, -2.75f);
            MethodInfo landing = GizmoMethod("LandingPredictorGizmo", out GizmoType landingOptions);
            MethodInfo jump = GizmoMethod("JumpPlanGizmo", out GizmoType jumpOptions);
            const GizmoType parentSelected = GizmoType.InSelectionHierarchy;
            EditorCalls.IsPlaying = false;
            try
            {
                List<DrawCall> preview = EditorCalls.DrawGizmo(landing, predictor, (int)parentSelected);
                List<DrawCall> plan = EditorCalls.DrawGizmo(jump, predictor, (int)parentSelected);

                Assert.That(UnityCalls(landingOptions, parentSelected), Is.True);
                Assert.That(preview.FindAll(c => c.Source == DrawSource.Gizmos), Is.Not.Empty, "the landing gizmo previews as for a selected predictor");
                Assert.That(UnityCalls(jumpOptions, parentSelected), Is.True, "so Unity must call the jump-plan gizmo too");
                Assert.That(plan, Is.Not.Empty, "which draws the plan");
                Assert.That(UnityCalls(jumpOptions, GizmoType.NotInSelectionHierarchy), Is.False, "never for an unrelated object: a plan costs predictions");
            }
            finally
            {
                EditorCalls.IsPlaying = true;
            }
        }
    }
}
