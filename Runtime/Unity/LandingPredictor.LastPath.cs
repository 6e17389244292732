using System;
using UnityEngine;

namespace Touchdown
{
    // The path of the latest body prediction, kept so that everything that draws it (LandingArcRenderer, the Scene-view gizmo, your
    // own code) reuses it instead of predicting again: one prediction per body per physics step.
    public sealed partial class LandingPredictor
    {
        /// <summary>Most points <see cref="LastPath"/> keeps; a longer flight is cut short and flagged (<see cref="LandingPrediction.PathTruncated"/>).</summary>
        public const int MaxPathPoints = 8192;

        Vector3[] m_LastPath = new Vector3[0];
        int m_LastPathCount;
        double m_LastPathFixedTime = double.NaN;

        /// <summary>
        /// The path of <see cref="LastPrediction"/>: where the body's position (<c>Rigidbody2D.position</c>; z = this transform's z)
        /// is at the predicted state, at every physics step up to the contact, then at the contact (or at the last step searched when
        /// nothing was hit). Empty before the first body prediction, after a settings change, and without a Rigidbody2D.
        /// <see cref="LandingPrediction.PathTruncated"/> of <see cref="LastPrediction"/> is true when the flight needed more than
        /// <see cref="MaxPathPoints"/> points. A view of the component's own buffer, valid until the next body prediction;
        /// reading it allocates nothing. The buffer holds the settings' step limit plus two points and grows only when a larger
        /// step limit needs more.
        /// </summary>
        public ReadOnlySpan<Vector3> LastPath => new ReadOnlySpan<Vector3>(m_LastPath, 0, m_LastPathCount);

        // True when LastPrediction and LastPath were made in the current physics step (this step's FixedUpdate or later) with the
        // settings as they are: what the arc renderer and the gizmo draw in Play mode instead of predicting again.
        internal bool HasCurrentPath =>
            m_LastPrediction.Status != LandingStatus.None && m_LastPathFixedTime == Time.fixedTimeAsDouble;

        // The buffer of body predictions: the launch, one point per step searched and the contact (EffectiveSteps + 2), capped.
        Vector3[] KeptPathBuffer(in PredictionSettings settings)
        {
            int needed = settings.Validate() == SettingsProblem.None ? (int)Math.Min(settings.EffectiveSteps + 2L, MaxPathPoints) : 0;
            if (m_LastPath.Length < needed)
                m_LastPath = new Vector3[needed]; // only when the step limit grows past every earlier one
            return m_LastPath;
        }

        // A settings change makes the kept path another settings' answer: drop it until the next body prediction.
        void ForgetLastPath()
        {
            m_LastPathCount = 0;
            m_LastPathFixedTime = double.NaN;
        }
    }
}
