using System;
using System.Numerics;

namespace Touchdown.Properties
{
    /// <summary>
    /// What the documentation promises, restated from the XML docs of <see cref="PredictionSettings"/>, <see cref="LaunchState"/>
    /// and <see cref="LandingStatus"/> with the <see cref="PredictionLimits"/> constants. Deliberately does not call
    /// <c>Validate()</c> or <c>IsValid</c>: the properties compare the code against these rules.
    /// </summary>
    public static class DocumentedRules
    {
        /// <summary>True when every settings field lies in its documented range (NaN never does): what Validate() accepts.</summary>
        /// <param name="s">The settings.</param>
        /// <returns>Whether the settings are valid.</returns>
        public static bool SettingsValid(in PredictionSettings s) => MotionValid(s) && BounceValid(s);

        /// <summary>True when every field a single prediction uses (all but the bounce fields) lies in its documented range.</summary>
        /// <param name="s">The settings.</param>
        /// <returns>Whether a prediction may proceed past validation.</returns>
        public static bool MotionValid(in PredictionSettings s) =>
            (s.Model == MotionModel.FixedStep || s.Model == MotionModel.Analytic || s.Model == MotionModel.Paper)
            && Within(s.FixedDeltaTime, PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep)
            && Within(s.TimeStep, PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep)
            && s.MaxSteps >= PredictionLimits.MinSteps && s.MaxSteps <= PredictionLimits.MaxSteps
            && s.MaxTime > 0f && s.MaxTime <= PredictionLimits.MaxPredictionTime
            && Within(s.ContactOffset, 0f, PredictionLimits.MaxContactOffset)
            && s.MaxTranslationSpeed >= PredictionLimits.MinTranslationSpeed
            && Within(s.MaxGroundAngle, 0f, PredictionLimits.MaxGroundAngle)
            && Within(s.RefinementTolerance, PredictionLimits.MinRefinementTolerance, PredictionLimits.MaxRefinementTolerance)
            && s.TerminalSpeed >= 0f // 0 and +∞: no cap
            && Within(s.RiseGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier)
            && Within(s.FallGravityMultiplier, 0f, PredictionLimits.MaxGravityMultiplier);

        /// <summary>True when the bounce fields (used only by bounce predictions) lie in their documented ranges.</summary>
        /// <param name="s">The settings.</param>
        /// <returns>Whether a bounce prediction may proceed past validation.</returns>
        public static bool BounceValid(in PredictionSettings s) =>
            s.MaxContacts >= 1 && s.MaxContacts <= 1000
            && s.BounceThreshold >= 0f && !float.IsInfinity(s.BounceThreshold)
            && s.BodyMaterial.Friction >= 0f && !float.IsInfinity(s.BodyMaterial.Friction)
            && s.BodyMaterial.Bounciness >= 0f && !float.IsInfinity(s.BodyMaterial.Bounciness);

        /// <summary>
        /// True when every launch value is finite, the position within <see cref="PredictionLimits.MaxCoordinate"/>, the velocity
        /// within <see cref="PredictionLimits.MaxSpeed"/>, gravity × gravityScale (as a float product) within
        /// <see cref="PredictionLimits.MaxAcceleration"/> and the damping in [0, <see cref="PredictionLimits.MaxLinearDamping"/>].
        /// </summary>
        /// <param name="l">The launch state.</param>
        /// <returns>Whether a prediction may proceed past launch validation.</returns>
        public static bool LaunchValid(in LaunchState l)
        {
            Vector2 g = new Vector2(l.Gravity.X * l.GravityScale, l.Gravity.Y * l.GravityScale);
            return Bounded(l.Position, PredictionLimits.MaxCoordinate)
                && Bounded(l.Velocity, PredictionLimits.MaxSpeed)
                && Bounded(g, PredictionLimits.MaxAcceleration)
                && Finite(l.GravityScale)
                && l.LinearDamping >= 0f && l.LinearDamping <= PredictionLimits.MaxLinearDamping;
        }

        /// <summary>
        /// <see cref="LandingStatus.Stationary"/>'s rule: no hook, zero velocity and zero acceleration at rest (the effective
        /// gravity times the fall multiplier, which applies to a body at rest along gravity).
        /// </summary>
        /// <param name="l">A valid launch.</param>
        /// <param name="s">Valid settings.</param>
        /// <param name="hasHook">Whether a custom acceleration hook is given.</param>
        /// <returns>True when the body can never move.</returns>
        public static bool Stationary(in LaunchState l, in PredictionSettings s, bool hasHook)
        {
            if (hasHook || l.Velocity.X != 0f || l.Velocity.Y != 0f)
                return false;
            float gx = l.Gravity.X * l.GravityScale * s.FallGravityMultiplier;
            float gy = l.Gravity.Y * l.GravityScale * s.FallGravityMultiplier;
            return gx == 0f && gy == 0f;
        }

        /// <summary>The model's step h or Δt (seconds).</summary>
        /// <param name="s">The settings.</param>
        /// <returns>FixedDeltaTime for the fixed-step model, TimeStep otherwise.</returns>
        public static float Step(in PredictionSettings s) => s.Model == MotionModel.FixedStep ? s.FixedDeltaTime : s.TimeStep;

        /// <summary>The documented classification: ground up to MaxGroundAngle, ceiling from 180° − MaxGroundAngle, wall between.</summary>
        /// <param name="angle">Degrees from up.</param>
        /// <param name="maxGroundAngle">Degrees.</param>
        /// <returns>The surface kind.</returns>
        public static SurfaceKind Classify(float angle, float maxGroundAngle) =>
            angle <= maxGroundAngle ? SurfaceKind.Ground : angle >= 180f - maxGroundAngle ? SurfaceKind.Ceiling : SurfaceKind.Wall;

        /// <summary>True when neither NaN nor infinite.</summary>
        /// <param name="v">A value.</param>
        /// <returns>Finiteness.</returns>
        public static bool Finite(float v) => !float.IsNaN(v) && !float.IsInfinity(v);

        /// <summary>True when both components are finite.</summary>
        /// <param name="v">A vector.</param>
        /// <returns>Finiteness.</returns>
        public static bool Finite(Vector2 v) => Finite(v.X) && Finite(v.Y);

        static bool Bounded(Vector2 v, float limit) => Finite(v) && Math.Abs(v.X) <= limit && Math.Abs(v.Y) <= limit;

        static bool Within(float v, float lo, float hi) => v >= lo && v <= hi;
    }
}
