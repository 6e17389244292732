using System;
using System.Collections.Generic;
using System.IO;
using Touchdown.Samples.LandingLegs;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The Landing Legs sample scene as Unity would play it: Samples~/LandingLegs/LandingLegs.unity loaded as authored (the
    /// camera, the level's colliders and the configured character, through the twin's <see cref="SceneLoader"/>), physics in
    /// SimulationMode2D.FixedUpdate, one frame per fixed step. Records every frame's rig state after LateUpdate and every
    /// OnCollisionEnter2D of the character.
    /// </summary>
    public sealed class DemoRun
    {
        /// <summary>The rig and prediction after one frame's LateUpdate.</summary>
        public struct FrameState
        {
            /// <summary>Fixed steps run so far.</summary>
            public int FixedSteps;
            /// <summary>Character body position (world units).</summary>
            public Vector2 Body;
            /// <summary>Rig IK weight.</summary>
            public float Weight;
            /// <summary>Foot (ankle) bone positions.</summary>
            public Vector2 FrontFoot, BackFoot;
            /// <summary>The rig's ankle targets this frame.</summary>
            public Vector2 FrontTarget, BackTarget;
            /// <summary>The predictor's latest prediction.</summary>
            public LandingPrediction Prediction;
            /// <summary>Every leg-drawing LineRenderer's points (world), for the image strip.</summary>
            public List<(Color Color, Vector3[] Points)> Lines;
            /// <summary>Every mesh triangle (world), for the image strip.</summary>
            public List<(Color Color, Vector3[] Triangle)> Meshes;
        }

        /// <summary>The frames, in order.</summary>
        public readonly List<FrameState> Frames = new List<FrameState>();

        /// <summary>The character's Enter messages (Step = fixed steps run when it came, i.e. the 1-based step that sent it).</summary>
        public ContactRecorder Contacts { get; private set; }

        /// <summary>The character's rig, after the first frame.</summary>
        public LandingLegRig Rig { get; private set; }

        /// <summary>The character's predictor, after the first frame.</summary>
        public LandingPredictor Predictor { get; private set; }

        /// <summary>The package root (the folder holding package.json), found upwards from the test assembly.</summary>
        public static string PackageRoot
        {
            get
            {
                for (DirectoryInfo dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
                {
                    if (File.Exists(Path.Combine(dir.FullName, "package.json")) && Directory.Exists(Path.Combine(dir.FullName, "Samples~")))
                        return dir.FullName;
                }
                throw new DirectoryNotFoundException("no package.json above " + AppContext.BaseDirectory);
            }
        }

        /// <summary>The sample scene file.</summary>
        public static string ScenePath => Path.Combine(PackageRoot, "Samples~", "LandingLegs", "LandingLegs.unity");

        /// <summary>Loads the sample scene into the twin (the package's and the sample's scripts resolved by their metas).</summary>
        /// <returns>The scene's GameObjects, in file order.</returns>
        public static List<GameObject> LoadScene() =>
            SceneLoader.Load(ScenePath, PackageRoot, typeof(LandingLegsDemo).Assembly, typeof(LandingPredictor).Assembly);

        /// <summary>Loads the scene and runs <paramref name="frames"/> frames.</summary>
        /// <param name="frames">Frames (each one fixed step of 0.02 s).</param>
        /// <param name="recordLines">True to copy every LineRenderer's points each frame.</param>
        /// <param name="beforeFirstFrame">Called after the scene objects exist, before the first frame.</param>
        public void Run(int frames, bool recordLines = false, System.Action beforeFirstFrame = null)
        {
            LoadScene();
            beforeFirstFrame?.Invoke();
            PlayerLoop.AfterFixedStep += () =>
            {
                if (Contacts != null)
                    Contacts.CurrentStep = PlayerLoop.FixedStepCount + 1;
            };
            PlayerLoop.EndOfFrame += () => Record(recordLines);
            for (int i = 0; i < frames; i++)
            {
                if (Contacts != null)
                    Contacts.CurrentStep = PlayerLoop.FixedStepCount + 1;
                PlayerLoop.Frame();
            }
        }

        void Record(bool recordLines)
        {
            if (Rig == null)
            {
                foreach (GameObject go in SceneGraph.Objects)
                {
                    if (go.GetComponent<LandingLegRig>() is LandingLegRig rig)
                    {
                        Rig = rig;
                        Predictor = rig.Predictor;
                        Contacts = go.AddComponent<ContactRecorder>();
                    }
                }
                if (Rig == null)
                    return;
            }
            var state = new FrameState
            {
                FixedSteps = PlayerLoop.FixedStepCount,
                Body = Predictor.Body.position,
                Weight = Rig.Weight,
                FrontFoot = Rig.FrontLeg.Foot.position,
                BackFoot = Rig.BackLeg.Foot.position,
                FrontTarget = Rig.FrontTarget,
                BackTarget = Rig.BackTarget,
                Prediction = Predictor.LastPrediction,
            };
            if (recordLines)
            {
                state.Lines = TwinImages.Lines();
                state.Meshes = TwinImages.Meshes();
            }
            Frames.Add(state);
        }
    }
}
