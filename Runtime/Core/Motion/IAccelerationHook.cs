using System.Numerics;

namespace Touchdown
{
    /// <summary>
    /// A controller's own per-step acceleration (wind, jet packs, gravity zones ...), added to gravity at every fixed step.
    /// Implement it on a struct and pass it by <c>ref</c>: the solver takes it through a generic constraint, so it is never boxed.
    /// Applies to <see cref="MotionModel.FixedStep"/>; the closed-form models cannot follow an arbitrary acceleration and
    /// return <see cref="LandingStatus.InvalidSettings"/> when given a hook.
    /// The search integrates the path a block of steps at a time (32 steps), so a hook is called, in order,
    /// for every step up to the contact and for up to 31 steps past it; a stateful hook handed back after the prediction
    /// has seen those steps too.
    /// </summary>
    public interface IAccelerationHook
    {
        /// <summary>Extra acceleration for the step that starts at <paramref name="time"/>.</summary>
        /// <param name="time">Seconds since the prediction started, at the start of the step.</param>
        /// <param name="position">Body position at the start of the step (world units).</param>
        /// <param name="velocity">Body velocity at the start of the step (world units per second).</param>
        /// <returns>Acceleration in world units per second², added to the effective gravity. Non-finite values end the prediction with <see cref="LandingStatus.LeftWorld"/>.</returns>
        Vector2 GetAcceleration(float time, Vector2 position, Vector2 velocity);
    }
}
