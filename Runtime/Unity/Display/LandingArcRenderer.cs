using System;
using Touchdown.Display;
using UnityEngine;

namespace Touchdown
{
    /// <summary>
    /// Shows a <see cref="LandingPredictor"/>'s predicted arc in the game itself: feeds the path into this GameObject's
    /// LineRenderer (thinned evenly to <see cref="MaxLinePoints"/>, keeping the launch and the contact) and moves an optional
    /// landing marker to the contact point, its up axis along the surface normal. With <see cref="Bounces"/> above 0 the line
    /// follows the body through up to that many bounces after the first contact (<see cref="LandingPredictor.PredictBounces(Vector2, Vector2, Span{BounceContact}, int, Vector3[], out int)"/>,
    /// keeping every contact when thinning) and the marker goes to the last contact. Refreshes every LateUpdate (after your Update
    /// sets <see cref="LaunchVelocity"/>). Showing the body's current flight without bounces it predicts nothing when the predictor
    /// has predicted in this physics step (its FixedUpdate in <see cref="PredictionUpdateMode.EveryFixedUpdate"/>, or your call):
    /// it draws <see cref="LandingPredictor.LastPath"/> of <see cref="LandingPredictor.LastPrediction"/>. Otherwise it predicts a
    /// hypothetical launch, which never raises the predictor's events nor replaces its <see cref="LandingPredictor.LastPrediction"/>.
    /// Allocates only when a buffer size changes; never throws.
    /// </summary>
    [AddComponentMenu("Touchdown/Landing Arc Renderer")]
    [RequireComponent(typeof(LineRenderer))]
    [DisallowMultipleComponent]
    [HelpURL(DocumentationLinks.GizmoAndInspector)]
    public sealed class LandingArcRenderer : MonoBehaviour
    {
        /// <summary>Fewest points a buffer may hold (a line needs two).</summary>
        public const int MinPoints = 2;

        /// <summary>Most points a buffer may hold; larger values are clamped.</summary>
        public const int MaxPoints = LandingPredictor.MaxPathPoints;

        [SerializeField, Tooltip("The predictor whose arc is shown. Reset looks for one on this GameObject and its parents.")]
        LandingPredictor m_Predictor;

        [SerializeField, Tooltip("Current Motion: where the body's present flight lands. Aimed Launch: where a launch with Launch Velocity from the body's position would land (set it from your aiming code).")]
        ArcSource m_Source = ArcSource.CurrentMotion;

        [SerializeField, Tooltip("Launch velocity for Aimed Launch (world units per second).")]
        Vector2 m_LaunchVelocity = new Vector2(4f, 6f);

        [SerializeField, Tooltip("Optional: moved to the predicted contact point and deactivated when nothing is hit. Use an object that is not this one or its parent.")]
        Transform m_LandingMarker;

        [SerializeField, Tooltip("Turn the marker so its up axis follows the surface normal (off: only move it).")]
        bool m_AlignMarkerToNormal = true;

        [SerializeField, Tooltip("Hide the line when no landing is predicted within the predictor's window (off: draw the arc to its end).")]
        bool m_HideWhenNoLanding;

        [SerializeField, Tooltip("Most path points predicted: the launch, one per step, the contact. A longer flight is cut short.")]
        [Min(MinPoints)]
        int m_MaxPathPoints = 512;

        [SerializeField, Tooltip("Most vertices handed to the LineRenderer; a longer path is thinned evenly, keeping both ends.")]
        [Min(MinPoints)]
        int m_MaxLinePoints = 64;

        [SerializeField, Tooltip("Bounces followed past the first contact, with the body's and the surfaces' Physics Material 2D; the marker goes to the last contact. 0 = stop at the first contact.")]
        [Range(0, LandingPredictor.MaxDrawnBounces)]
        int m_Bounces;

        LineRenderer m_Line;
        Vector3[] m_Path;
        Vector3[] m_Points;
        BounceContact[] m_Contacts;
        int[] m_ContactIndices;
        LandingPrediction m_Prediction;
        LandingPrediction m_LastContact;
        BounceResult m_BounceResult;

        /// <summary>The predictor whose arc is shown; null shows nothing.</summary>
        public LandingPredictor Predictor { get => m_Predictor; set => m_Predictor = value; }

        /// <summary>
        /// Which flight is shown. False (the default): the body's present flight, from the Rigidbody2D's position and velocity now;
        /// nothing is shown without a non-static Rigidbody2D. True: a launch that has not happened, from the body's position (the
        /// transform's without a Rigidbody2D) with <see cref="LaunchVelocity"/>, which your aiming code sets each frame (a jump preview).
        /// </summary>
        public bool AimedLaunch { get => m_Source == ArcSource.AimedLaunch; set => m_Source = value ? ArcSource.AimedLaunch : ArcSource.CurrentMotion; }

        /// <summary>Launch velocity shown with <see cref="AimedLaunch"/> (world units per second). Non-finite values give an invalid prediction and hide the arc.</summary>
        public Vector2 LaunchVelocity { get => m_LaunchVelocity; set => m_LaunchVelocity = value; }

        /// <summary>Optional transform moved to the contact point; deactivated while there is no contact (unless it holds this component).</summary>
        public Transform LandingMarker { get => m_LandingMarker; set => m_LandingMarker = value; }

        /// <summary>True to turn the marker so its up axis follows the surface normal.</summary>
        public bool AlignMarkerToNormal { get => m_AlignMarkerToNormal; set => m_AlignMarkerToNormal = value; }

        /// <summary>True to hide the line while no landing is predicted.</summary>
        public bool HideWhenNoLanding { get => m_HideWhenNoLanding; set => m_HideWhenNoLanding = value; }

        /// <summary>Capacity of the path buffer, [<see cref="MinPoints"/>, <see cref="MaxPoints"/>]; setting a new size reallocates it once.</summary>
        public int MaxPathPoints { get => m_MaxPathPoints; set { m_MaxPathPoints = ClampPoints(value); EnsureBuffers(); } }

        /// <summary>Most LineRenderer vertices, [<see cref="MinPoints"/>, <see cref="MaxPoints"/>]; setting a new size reallocates once.</summary>
        public int MaxLinePoints { get => m_MaxLinePoints; set { m_MaxLinePoints = ClampPoints(value); EnsureBuffers(); } }

        /// <summary>
        /// Bounces the line follows past the first contact, [0, <see cref="LandingPredictor.MaxDrawnBounces"/>]; 0 (the default) stops
        /// at the first contact. Setting a new value reallocates the contact buffers once.
        /// </summary>
        public int Bounces { get => m_Bounces; set { m_Bounces = ClampBounces(value); EnsureBuffers(); } }

        /// <summary>The contact sequence behind what is shown now with <see cref="Bounces"/> above 0 (<c>default</c>, status None, otherwise).</summary>
        public BounceResult BounceResult => m_BounceResult;

        /// <summary>The contacts of <see cref="BounceResult"/>, first to last; empty with <see cref="Bounces"/> 0. Valid until the next refresh.</summary>
        public ReadOnlySpan<BounceContact> Contacts =>
            m_Contacts == null ? ReadOnlySpan<BounceContact>.Empty : new ReadOnlySpan<BounceContact>(m_Contacts, 0, Math.Min(m_BounceResult.Count, m_Contacts.Length));

        /// <summary>The prediction behind what is shown now, its first contact through bounces (<c>default</c>, status None, before the first refresh or without a source).</summary>
        public LandingPrediction Prediction => m_Prediction;

        void Reset()
        {
            m_Predictor = GetComponentInParent<LandingPredictor>();
            if (TryGetComponent(out LineRenderer line))
                line.useWorldSpace = true; // the path is in world space
        }

        void OnValidate()
        {
            m_MaxPathPoints = ClampPoints(m_MaxPathPoints);
            m_MaxLinePoints = ClampPoints(m_MaxLinePoints);
            m_Bounces = ClampBounces(m_Bounces);
        }

        void Awake() => EnsureBuffers();

        void LateUpdate() => Refresh();

        void OnDisable()
        {
            m_Prediction = default;
            m_BounceResult = default;
            if (m_Line != null)
                m_Line.positionCount = 0;
            ShowMarker(false);
        }

        /// <summary>
        /// Predicts now and updates the line and the marker (LateUpdate calls it; call it yourself after changing the aim
        /// mid-frame). Shows nothing without a predictor or, showing the current flight (<see cref="AimedLaunch"/> false), without a moving body.
        /// </summary>
        /// <returns>True when a landing was found (the marker is then at <see cref="LandingPrediction.Point"/>, of the last contact through bounces).</returns>
        public bool Refresh()
        {
            EnsureBuffers();
            if (m_Line == null && !TryGetComponent(out m_Line))
                return false;
            if (!Predict(out int count))
            {
                m_Prediction = default;
                m_BounceResult = default;
                m_Line.positionCount = 0;
                ShowMarker(false);
                return false;
            }
            ArcOutcome outcome = ArcOutcomes.From(m_Prediction.Status, m_Prediction.Surface);
            bool contact = ArcOutcomes.HasContact(outcome);
            bool showLine = count >= MinPoints && (contact || (outcome == ArcOutcome.NoLanding && !m_HideWhenNoLanding));
            int shown = showLine ? Thin(count) : 0;
            if (shown > 0 && !m_Line.useWorldSpace)
            {
                for (int i = 0; i < shown; i++)
                    m_Points[i] = transform.InverseTransformPoint(m_Points[i]);
            }
            m_Line.positionCount = shown;
            if (shown > 0)
                m_Line.SetPositions(m_Points); // entries past positionCount are ignored
            PlaceMarker(contact);
            return m_Prediction.HasLanded;
        }

        bool Predict(out int count)
        {
            count = 0;
            LandingPredictor predictor = m_Predictor;
            if (predictor == null)
                return false;
            Rigidbody2D body = predictor.Body;
            Vector2 position, velocity;
            if (m_Source == ArcSource.AimedLaunch)
            {
                position = body != null ? body.position : (Vector2)predictor.transform.position;
                velocity = m_LaunchVelocity;
            }
            else
            {
                if (body == null || body.bodyType == RigidbodyType2D.Static)
                    return false;
                position = body.position;
                velocity = body.GetLinearVelocity();
            }
            m_BounceResult = default;
            if (m_Bounces == 0 && m_Source != ArcSource.AimedLaunch && Application.isPlaying && predictor.HasCurrentPath)
            {
                // The predictor's own prediction of this physics step: drawn as it is, without predicting again.
                ReadOnlySpan<Vector3> kept = predictor.LastPath;
                count = Math.Min(kept.Length, m_Path.Length);
                kept.Slice(0, count).CopyTo(m_Path);
                m_Prediction = predictor.LastPrediction;
                m_LastContact = m_Prediction;
                return true;
            }
            if (m_Bounces > 0)
            {
                m_BounceResult = predictor.PredictBounces(position, velocity, m_Contacts, m_Bounces + 1, m_Path, out count);
                if (m_BounceResult.Count > 0)
                {
                    m_Prediction = predictor.GetContactPrediction(m_Contacts[0]);
                    m_LastContact = predictor.GetContactPrediction(m_Contacts[m_BounceResult.Count - 1]);
                    return true;
                }
            }
            // No bounces asked for, or no contact at all: the first-contact prediction says why (and draws the same flight).
            predictor.TryPredictLanding(position, velocity, out m_Prediction, m_Path, out count);
            m_LastContact = m_Prediction;
            return true;
        }

        // The path thinned to the line budget; through bounces every contact's point is kept.
        int Thin(int count)
        {
            var path = new ReadOnlySpan<Vector3>(m_Path, 0, count);
            int contacts = Math.Min(m_BounceResult.Count, m_Contacts.Length);
            if (contacts == 0)
                return ArcPolyline.Resample(path, m_Points);
            for (int i = 0; i < contacts; i++)
                m_ContactIndices[i] = m_Contacts[i].PathIndex;
            return ArcPolyline.ResampleKeeping(path, new ReadOnlySpan<int>(m_ContactIndices, 0, contacts), m_Points);
        }

        void PlaceMarker(bool contact)
        {
            Transform marker = m_LandingMarker;
            if (marker == null)
                return;
            if (contact)
            {
                Vector2 point = m_LastContact.Point;
                var position = new Vector3(point.x, point.y, marker.position.z);
                if (m_AlignMarkerToNormal)
                    marker.SetPositionAndRotation(position, Quaternion.Euler(0f, 0f, MarkerGeometry.UpAngleDegrees(m_LastContact.Result.Normal)));
                else
                    marker.position = position;
            }
            ShowMarker(contact);
        }

        // Deactivating the marker would stop this component if the marker is this object or one of its parents: then it stays on.
        void ShowMarker(bool visible)
        {
            Transform marker = m_LandingMarker;
            if (marker == null || transform.IsChildOf(marker))
                return;
            GameObject markerObject = marker.gameObject;
            if (markerObject.activeSelf != visible)
                markerObject.SetActive(visible);
        }

        void EnsureBuffers()
        {
            int path = ClampPoints(m_MaxPathPoints), line = ClampPoints(m_MaxLinePoints);
            if (m_Path == null || m_Path.Length != path)
                m_Path = new Vector3[path];
            if (m_Points == null || m_Points.Length != line)
                m_Points = new Vector3[line];
            int contacts = ClampBounces(m_Bounces) + 1;
            if (m_Contacts == null || m_Contacts.Length != contacts)
            {
                m_Contacts = new BounceContact[contacts];
                m_ContactIndices = new int[contacts];
            }
        }

        static int ClampPoints(int points) => Math.Max(MinPoints, Math.Min(MaxPoints, points));

        static int ClampBounces(int bounces) => Math.Max(0, Math.Min(LandingPredictor.MaxDrawnBounces, bounces));
    }
}
