using System;
using UnityEngine;
#if TOUCHDOWN_2D_ANIMATION
using UnityEngine.U2D.IK;
#endif

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// Draws the authored character (the Character object in LandingLegs.unity: a 0.5 × 1.6 m capsule whose hips sit 0.92 m above
    /// the soles on 0.44 + 0.44 m legs): a torso and a head under the rig's pelvis, a <see cref="LegLineView"/> per leg, and, when
    /// asked, the prediction views (the package's <see cref="LandingArcRenderer"/> with a contact ring, and the sample's
    /// <see cref="FootTargetView"/>). With 2D Animation it can hand the legs to LimbSolver2D components. The headless CLI's
    /// <c>legs</c> command draws the same figure.
    /// </summary>
    static class DemoCharacter
    {
        /// <summary>Adds the drawing objects (and optional solvers) to the character of <paramref name="rig"/>.</summary>
        public static void Decorate(LandingLegRig rig, Material material, bool showPrediction, bool useLimbSolver2D)
        {
            Transform root = rig.transform;
            Transform body = rig.Pelvis != null ? rig.Pelvis : root;
            DemoArt.MeshObject("Torso", body, new Vector2(0f, 0.3f), DemoArt.Capsule(0.36f, 0.56f, DemoArt.Body), material, 3);
            DemoArt.MeshObject("Head", body, new Vector2(0f, 0.68f), DemoArt.Capsule(0.24f, 0.24f, DemoArt.Body), material, 3);
#if TOUCHDOWN_2D_ANIMATION
            if (useLimbSolver2D && rig.FrontLeg.IsComplete && rig.BackLeg.IsComplete)
            {
                rig.FrontLeg.LimbSolver = LimbSolver(root, rig.FrontLeg);
                rig.BackLeg.LimbSolver = LimbSolver(root, rig.BackLeg);
                rig.UpdateLimbSolvers = true; // no IKManager2D in this scene: the rig runs the solvers itself
                rig.Configure(rig.Predictor, rig.Pelvis, rig.FrontLeg, rig.BackLeg);
            }
#endif
            View("Front Leg View", root, rig, true, material, DemoArt.FrontLeg, 4);
            View("Back Leg View", root, rig, false, material, DemoArt.BackLeg, 2);
            if (!showPrediction)
                return;
            // The package's arc renderer draws the flight and moves a ring to the contact; the sample's view adds the foot targets.
            var prediction = new GameObject("Prediction View");
            prediction.transform.SetParent(root, false);
            LineRenderer arcLine = DemoArt.Line("Arc", prediction.transform, material, DemoArt.Prediction, 0.025f, 5);
            LandingArcRenderer arc = arcLine.gameObject.AddComponent<LandingArcRenderer>();
            arc.Predictor = rig.Predictor;
            arc.HideWhenNoLanding = true;
            arc.LandingMarker = Ring(prediction.transform, material).transform;
            prediction.AddComponent<FootTargetView>().Configure(rig,
                DemoArt.Line("Foot Targets", prediction.transform, material, DemoArt.Prediction, 0.06f, 5), arc);
        }

        static void View(string name, Transform root, LandingLegRig rig, bool front, Material material, Color color, int order)
        {
            var view = new GameObject(name);
            view.transform.SetParent(root, false);
            view.AddComponent<LegLineView>().Configure(rig, front,
                DemoArt.Line("Leg", view.transform, material, color, 0.09f, order),
                DemoArt.Line("Sole", view.transform, material, color, 0.06f, order));
        }

        // A ring of radius 0.1 m in its own space: the arc renderer moves it to the contact point.
        static LineRenderer Ring(Transform parent, Material material)
        {
            LineRenderer ring = DemoArt.Line("Contact Marker", parent, material, DemoArt.Prediction, 0.03f, 5);
            ring.useWorldSpace = false;
            ring.loop = true;
            const int points = 16;
            ring.positionCount = points;
            for (int i = 0; i < points; i++)
            {
                float angle = i * (2f * MathF.PI / points);
                ring.SetPosition(i, new Vector3(0.1f * MathF.Cos(angle), 0.1f * MathF.Sin(angle), 0f));
            }
            return ring;
        }

#if TOUCHDOWN_2D_ANIMATION
        static LimbSolver2D LimbSolver(Transform root, LegChain leg)
        {
            var holder = new GameObject(leg.Foot.name + " Limb Solver 2D");
            holder.transform.SetParent(root, false);
            LimbSolver2D solver = holder.AddComponent<LimbSolver2D>();
            solver.GetChain(0).effector = leg.Foot;
            solver.Initialize();
            return solver;
        }
#endif
    }
}
