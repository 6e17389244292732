using Touchdown;
using UnityEngine;

public sealed class LedgeJumper : MonoBehaviour
{
    [SerializeField] LandingPredictor m_Predictor;   // on the enemy, next to its Rigidbody2D
    [SerializeField] Rigidbody2D m_Body;
    [SerializeField] float m_JumpSpeed = 9f;         // the enemy's jump speed, world units per second

    // Called by the AI when it wants to reach a point on a ledge (e.g. the top of the platform the player stands on).
    public bool TryJumpTo(Vector2 ledgePoint)
    {
        // Its own jump speed, low arc first: the planner tries the high arc itself when the low one is blocked.
        if (!m_Predictor.TryPlanJump(ledgePoint, JumpConstraint.Speed(m_JumpSpeed), out PlannedJump jump))
        {
            // Blocked: jump.Collider is in the way (jump.Landing.Point says where). Unreachable: too far for this speed.
            return false;
        }
        jump.ApplyTo(m_Body);                          // sets linearVelocity (velocity before Unity 6000.0.11)
        return true;                                  // it touches ledgePoint after jump.FlightTime seconds
    }
}
