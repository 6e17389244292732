using Touchdown;
using UnityEngine;

public class LandingAnimator : MonoBehaviour
{
    [SerializeField] LandingPredictor m_Predictor; // next to the character's Rigidbody2D

    void OnEnable() => m_Predictor.LandingImminent += OnLandingImminent;
    void OnDisable() => m_Predictor.LandingImminent -= OnLandingImminent;

    void Update()
    {
        // Refreshed once per physics step (Update Mode: Every Fixed Update): read it, do not predict again.
        LandingPrediction landing = m_Predictor.LastPrediction;
        if (landing.HasLanded && landing.Surface == SurfaceKind.Ground)
            Debug.DrawLine(transform.position, landing.Point); // touchdown in m_Predictor.TimeToLand seconds
    }

    // Once per flight, Imminent Lead Time (0.15 s by default) before the touch.
    void OnLandingImminent(LandingPrediction landing) =>
        Debug.Log($"Landing at {landing.Point} in {m_Predictor.TimeToLand:F2} s");
}
