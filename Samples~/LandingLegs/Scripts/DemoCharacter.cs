using System;
using Touchdown.Samples.LandingLegs.Animation;
using UnityEngine;
#if TOUCHDOWN_2D_ANIMATION
using UnityEngine.U2D.IK;
#endif

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// Builds the demo character in code: a dynamic Rigidbody2D with a 0.5 × 1.6 m CapsuleCollider2D, a <see cref="LandingPredictor"/>
    /// (casting that capsule), the <see cref="LandingLegsCharacter"/> controller and a <see cref="LandingLegRig"/> over two
    /// 0.44 + 0.44 m legs whose hips sit 0.92 m above the soles. The headless CLI's <c>legs</c> command draws the same rig.
    /// </summary>
    static class DemoCharacter
    {
        /// <summary>Capsule width and height (world units).</summary>
        public static readonly Vector2 Size = new Vector2(0.5f, 1.6f);

        /// <summary>Hip joint height above the capsule's centre (world units): 0.92 above the sole.</summary>
        public const float HipHeight = 0.12f;

        /// <summary>Hip → knee and knee → ankle (world units).</summary>
        public const float BoneLength = 0.44f;

        /// <summary>Ankle above the sole (world units), also the rig's Ankle Height.</summary>
        public const float AnkleHeight = 0.08f;

        /// <summary>Creates the character under <paramref name="parent"/> at <paramref name="position"/> (world units).</summary>
        /// <returns>The character's controller (on the root, with the Rigidbody2D, predictor and rig).</returns>
        public static LandingLegsCharacter Build(Transform parent, Vector2 position, Material material, bool showPrediction, bool useLimbSolver2D)
        {
            var root = new GameObject("Character");
            root.transform.SetParent(parent, false);
            root.transform.position = position;

            Rigidbody2D body = root.AddComponent<Rigidbody2D>();
            body.freezeRotation = true;
            body.interpolation = RigidbodyInterpolation2D.Interpolate;
            CapsuleCollider2D capsule = root.AddComponent<CapsuleCollider2D>();
            capsule.size = Size;
            capsule.direction = CapsuleDirection2D.Vertical;
            var grip = new PhysicsMaterial2D("Character Grip") { friction = 1f, bounciness = 0f };
            capsule.sharedMaterial = grip; // holds the character on the 21.8° slopes (mixed friction √(1 × 0.4) > tan 21.8°)
            LandingPredictor predictor = root.AddComponent<LandingPredictor>();
            LandingLegsCharacter controller = root.AddComponent<LandingLegsCharacter>();

            // Pelvis (lowered by the crouch) → torso, head and both hips; each hip → knee → ankle, authored facing +X.
            var pelvis = new GameObject("Pelvis").transform;
            pelvis.SetParent(root.transform, false);
            DemoArt.MeshObject("Torso", pelvis, new Vector2(0f, 0.3f), DemoArt.Capsule(0.36f, 0.56f, DemoArt.Body), material, 3);
            DemoArt.MeshObject("Head", pelvis, new Vector2(0f, 0.68f), DemoArt.Capsule(0.24f, 0.24f, DemoArt.Body), material, 3);
            LegChain front = Leg("Front", pelvis, 0.04f);
            LegChain back = Leg("Back", pelvis, -0.04f);

            LandingLegRig rig = root.AddComponent<LandingLegRig>();
            rig.Configure(predictor, pelvis, front, back);
#if TOUCHDOWN_2D_ANIMATION
            if (useLimbSolver2D)
            {
                front.LimbSolver = LimbSolver(root.transform, front);
                back.LimbSolver = LimbSolver(root.transform, back);
                rig.UpdateLimbSolvers = true; // no IKManager2D in this scene: the rig runs the solvers itself
                rig.Configure(predictor, pelvis, front, back);
            }
#endif

            View("Front Leg View", root.transform, rig, true, material, DemoArt.FrontLeg, 4);
            View("Back Leg View", root.transform, rig, false, material, DemoArt.BackLeg, 2);
            if (!showPrediction)
                return controller;
            // The package's arc renderer draws the flight and moves a ring to the contact; the sample's view adds the foot targets.
            var prediction = new GameObject("Prediction View");
            prediction.transform.SetParent(root.transform, false);
            LineRenderer arcLine = DemoArt.Line("Arc", prediction.transform, material, DemoArt.Prediction, 0.025f, 5);
            LandingArcRenderer arc = arcLine.gameObject.AddComponent<LandingArcRenderer>();
            arc.Predictor = predictor;
            arc.HideWhenNoLanding = true;
            arc.LandingMarker = Ring(prediction.transform, material).transform;
            prediction.AddComponent<FootTargetView>().Configure(rig,
                DemoArt.Line("Foot Targets", prediction.transform, material, DemoArt.Prediction, 0.06f, 5), arc);
            return controller;
        }

        // Rest pose, standing: the ankle 0.84 m below the hip (AnkleHeight above the sole), the knee 0.131 m forward so that
        // both bones are BoneLength long: √(0.44² − 0.42²) = 0.131.
        static LegChain Leg(string name, Transform pelvis, float x)
        {
            Transform hip = Bone(name + " Hip", pelvis, new Vector2(x, HipHeight));
            Transform knee = Bone(name + " Knee", hip, new Vector2(0.131f, -0.42f));
            Transform foot = Bone(name + " Foot", knee, new Vector2(-0.131f, -0.42f));
            return new LegChain(hip, knee, foot, BendDirection.CounterClockwise);
        }

        static Transform Bone(string name, Transform parent, Vector2 localPosition)
        {
            Transform bone = new GameObject(name).transform;
            bone.SetParent(parent, false);
            bone.localPosition = localPosition;
            return bone;
        }

        static void View(string name, Transform root, LandingLegRig rig, bool front, Material material, Color color, int order)
        {
            var view = new GameObject(name);
            view.transform.SetParent(root, false);
            view.AddComponent<LegLineView>().Configure(rig, front,
                DemoArt.Line("Leg", view.transform, material, color, 0.09f, order),
                DemoArt.Line("Sole", view.transform, material, color, 0.06f, order),
                AnkleHeight);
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
