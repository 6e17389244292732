using UnityEngine;

namespace Touchdown.Samples.LandingLegs
{
    /// <summary>
    /// Dresses the sample scene when it plays. The level (an EdgeCollider2D ground profile and three BoxCollider2D stairs) and the
    /// character (a Rigidbody2D capsule with a configured <see cref="LandingPredictor"/>, the <see cref="LandingLegsCharacter"/>
    /// controller and a <see cref="LandingLegRig"/> over its leg bones) are authored in the scene, so the Inspector and the
    /// Edit-mode jump preview show them; at Start this adds what only exists at run time: the meshes and LineRenderers that draw
    /// the level, the body and the legs, the prediction views, and (with 2D Animation, when asked) LimbSolver2D components.
    /// The sample needs no sprites, prefabs or extra packages.
    /// </summary>
    [AddComponentMenu("Touchdown/Samples/Landing Legs Demo")]
    [DisallowMultipleComponent]
    public sealed class LandingLegsDemo : MonoBehaviour
    {
        [SerializeField, Tooltip("The level whose EdgeCollider2D and BoxCollider2D children are drawn.")]
        Transform m_Level;

        [SerializeField, Tooltip("The character whose body, legs and prediction are drawn.")]
        LandingLegRig m_Character;

        [SerializeField, Tooltip("The camera whose background takes the demo's sky colour. Empty: Camera.main.")]
        Camera m_Camera;

        [SerializeField, Tooltip("Draw the predicted path, contact point and foot targets while the character is in the air.")]
        bool m_ShowPrediction = true;

#if TOUCHDOWN_2D_ANIMATION
        [SerializeField, Tooltip("2D Animation is installed: solve the legs with LimbSolver2D components instead of the rig's built-in solver.")]
        bool m_UseLimbSolver2D;
#endif

        /// <summary>The level drawn at Start (its EdgeCollider2D and BoxCollider2D children).</summary>
        public Transform Level { get => m_Level; set => m_Level = value; }

        /// <summary>The character drawn at Start.</summary>
        public LandingLegRig Character { get => m_Character; set => m_Character = value; }

        void Reset()
        {
            m_Camera = Camera.main;
            m_ShowPrediction = true;
#if TOUCHDOWN_2D_ANIMATION
            m_UseLimbSolver2D = false;
#endif
        }

        void Start()
        {
            Material material = DemoArt.CreateMaterial(this);
            if (m_Level != null)
                DemoLevel.Decorate(m_Level, material);
            if (m_Character != null)
            {
                bool limbSolver = false;
#if TOUCHDOWN_2D_ANIMATION
                limbSolver = m_UseLimbSolver2D;
#endif
                DemoCharacter.Decorate(m_Character, material, m_ShowPrediction, limbSolver);
            }
            Camera view = m_Camera != null ? m_Camera : Camera.main;
            if (view != null)
                view.backgroundColor = DemoArt.Sky;
        }
    }
}
