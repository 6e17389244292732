namespace Touchdown
{
    /// <summary>
    /// Which of the engine's collision detection modes the fixed-step model predicts (Unity's
    /// <c>Rigidbody2D.collisionDetectionMode</c>). The two differ in the step that registers a contact and in whether a
    /// fast body can pass through thin geometry; <c>Documentation~/how-it-works.md</c> derives both from Box2D's step order.
    /// The analytic and paper models predict the geometric touch and ignore this setting.
    /// </summary>
    public enum CollisionDetection
    {
        /// <summary>Continuous collision (Unity's <c>CollisionDetectionMode2D.Continuous</c>): the engine sweeps the body between steps, so nothing is passed through. The default.</summary>
        Continuous = 0,

        /// <summary>Discrete collision (Unity's <c>CollisionDetectionMode2D.Discrete</c>, the Rigidbody2D default): only contacts at each step's new position are found, so a fast body can pass through thin geometry.</summary>
        Discrete = 1,
    }
}
