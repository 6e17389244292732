namespace Touchdown
{
    /// <summary>
    /// The outcome of one jump plan (<c>LandingSolver.PlanJump</c>). The invalid-input values mean what the prediction statuses of
    /// the same name mean; nothing was cast for them.
    /// </summary>
    public enum JumpPlanStatus
    {
        /// <summary>No plan has been made (the value of <c>default(JumpPlan)</c>).</summary>
        None = 0,

        /// <summary>
        /// A velocity was found: its prediction first touches a surface within the tolerance of the target, and it meets the
        /// constraint. <see cref="JumpPlan.Velocity"/> and <see cref="JumpPlan.Landing"/> are valid.
        /// </summary>
        Found = 1,

        /// <summary>
        /// Velocities meeting the constraint exist, but on every arc tried the body touches something else first (or starts
        /// inside something it moves into). <see cref="JumpPlan.Velocity"/> is the arc asked for and <see cref="JumpPlan.Landing"/>
        /// says what blocks it: the contact point, normal, surface id, body position and time.
        /// </summary>
        Blocked = 2,

        /// <summary>
        /// No velocity within the limits reaches the target under the constraint: the speed is below the smallest that reaches
        /// it, the flight time is outside the searched window, the apex is below the target (or there is no gravity to have
        /// one), the flight would exceed the speed cap or the prediction window, the target has no surface there for the body to
        /// touch (it passes through the point), the corrections of the aim for the probe's extent were still closing in when
        /// the six predictions allowed per arc ran out, or the iteration budget ran out. When an arc through the target was tried,
        /// <see cref="JumpPlan.Velocity"/> and <see cref="JumpPlan.Landing"/> describe it; otherwise they are zero.
        /// </summary>
        Unreachable = 3,

        /// <summary>The launch state or the target holds a NaN or infinite value or a magnitude beyond the prediction limits (as <see cref="LandingStatus.InvalidLaunch"/>; the launch velocity is ignored).</summary>
        InvalidLaunch = 4,

        /// <summary>The settings fail <see cref="PredictionSettings.Validate"/>, or the constraint or tolerance is invalid (as <see cref="LandingStatus.InvalidSettings"/>).</summary>
        InvalidSettings = 5,

        /// <summary>The caster cannot sweep its probe shape (as <see cref="LandingStatus.UnsupportedProbe"/>).</summary>
        UnsupportedProbe = 6,
    }
}
