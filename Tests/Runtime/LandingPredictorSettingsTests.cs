using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// One source of settings: a new component, RestoreDefaults (the inspector's Reset) and the clamps' NaN fallbacks all give the
    /// same values, the core's defaults for the motion settings; "no terminal speed" is 0 on the component and plain gravity in
    /// the core, and a terminal speed set on the component reaches the prediction.
    /// </summary>
    public sealed class LandingPredictorSettingsTests : PhysicsWorldFixture
    {
        [Test]
        public void NewComponent_MotionSettings_AreTheCoreDefaults()
        {
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            PredictionSettings core = PredictionSettings.Default;

            PredictionSettings settings = predictor.Settings;

            Assert.That(settings.Model, Is.EqualTo(core.Model));
            Assert.That(settings.TimeStep, Is.EqualTo(core.TimeStep));
            Assert.That(settings.MaxSteps, Is.EqualTo(core.MaxSteps));
            Assert.That(settings.MaxTime, Is.EqualTo(core.MaxTime));
            Assert.That(settings.MaxGroundAngle, Is.EqualTo(core.MaxGroundAngle));
            Assert.That(predictor.TerminalSpeed, Is.EqualTo(0f), "0 = no terminal speed");
            Assert.That(settings.IsPlainGravity, Is.True, "which the core reads as plain gravity");
            Assert.That(settings.Validate(), Is.EqualTo(SettingsProblem.None));
        }

        [Test]
        public void RestoreDefaults_AfterChangingEverything_EqualsANewComponent()
        {
            LandingPredictor fresh = CreateBody("Fresh", new Vector2(5f, 3f), Vector2.zero);
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            predictor.Model = MotionModel.Analytic;
            predictor.TimeStep = 0.01f;
            predictor.MaxSteps = 50;
            predictor.MaxTime = 2f;
            predictor.TerminalSpeed = 7f;
            predictor.RiseGravityMultiplier = 2f;
            predictor.FallGravityMultiplier = 3f;
            predictor.GroundLayers = 1;
            predictor.CastShape = CastShape.Box;
            predictor.ProbeOffset = new Vector2(1f, 1f);
            predictor.ProbeRadius = 2f;
            predictor.ProbeSize = new Vector2(3f, 4f);
            predictor.CapsuleDirection = CapsuleDirection2D.Horizontal;
            predictor.MaxGroundAngle = 10f;
            predictor.IncludeTriggers = true;
            predictor.OneWayPlatforms = false;
            predictor.UpdateMode = PredictionUpdateMode.EveryFixedUpdate;
            predictor.ImminentLeadTime = 1f;
            predictor.PreviewLaunchVelocity = new Vector2(-1f, -1f);
            predictor.PreviewBounces = 3;
            predictor.PreviewJump = true;
            predictor.PreviewJumpTarget = new Vector2(-7f, 2f);
            predictor.PreviewJumpConstraint = JumpConstraint.Speed(5f, true);

            predictor.RestoreDefaults();

            Assert.That(predictor.Model, Is.EqualTo(fresh.Model));
            Assert.That(predictor.TimeStep, Is.EqualTo(fresh.TimeStep));
            Assert.That(predictor.MaxSteps, Is.EqualTo(fresh.MaxSteps));
            Assert.That(predictor.MaxTime, Is.EqualTo(fresh.MaxTime));
            Assert.That(predictor.TerminalSpeed, Is.EqualTo(fresh.TerminalSpeed));
            Assert.That(predictor.RiseGravityMultiplier, Is.EqualTo(fresh.RiseGravityMultiplier));
            Assert.That(predictor.FallGravityMultiplier, Is.EqualTo(fresh.FallGravityMultiplier));
            Assert.That(predictor.GroundLayers.value, Is.EqualTo(fresh.GroundLayers.value));
            Assert.That(predictor.CastShape, Is.EqualTo(fresh.CastShape));
            Assert.That(predictor.ProbeOffset, Is.EqualTo(fresh.ProbeOffset));
            Assert.That(predictor.ProbeRadius, Is.EqualTo(fresh.ProbeRadius));
            Assert.That(predictor.ProbeSize, Is.EqualTo(fresh.ProbeSize));
            Assert.That(predictor.CapsuleDirection, Is.EqualTo(fresh.CapsuleDirection));
            Assert.That(predictor.MaxGroundAngle, Is.EqualTo(fresh.MaxGroundAngle));
            Assert.That(predictor.IncludeTriggers, Is.EqualTo(fresh.IncludeTriggers));
            Assert.That(predictor.OneWayPlatforms, Is.EqualTo(fresh.OneWayPlatforms));
            Assert.That(predictor.ImminentLeadTime, Is.EqualTo(fresh.ImminentLeadTime));
            Assert.That(predictor.PreviewLaunchVelocity, Is.EqualTo(fresh.PreviewLaunchVelocity));
            Assert.That(predictor.PreviewBounces, Is.EqualTo(fresh.PreviewBounces));
            Assert.That(predictor.PreviewJump, Is.EqualTo(fresh.PreviewJump));
            Assert.That(predictor.PreviewJumpTarget, Is.EqualTo(fresh.PreviewJumpTarget));
            Assert.That(predictor.PreviewJumpConstraint.Value, Is.EqualTo(fresh.PreviewJumpConstraint.Value));
            Assert.That(predictor.PreviewJumpConstraint.HighArc, Is.EqualTo(fresh.PreviewJumpConstraint.HighArc));
        }

        [Test]
        public void Setters_NaNOrOutOfRange_FallBackToTheDefaultOrClamp()
        {
            LandingPredictor fresh = CreateBody("Fresh", new Vector2(5f, 3f), Vector2.zero);
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);

            predictor.TimeStep = float.NaN;
            predictor.MaxTime = float.NaN;
            predictor.ProbeRadius = float.NaN;
            predictor.ProbeSize = new Vector2(float.NaN, -1f);
            predictor.ImminentLeadTime = float.NaN;
            predictor.TerminalSpeed = -3f;

            Assert.That(predictor.TimeStep, Is.EqualTo(fresh.TimeStep));
            Assert.That(predictor.MaxTime, Is.EqualTo(fresh.MaxTime));
            Assert.That(predictor.ProbeRadius, Is.EqualTo(fresh.ProbeRadius));
            Assert.That(predictor.ProbeSize.x, Is.EqualTo(fresh.ProbeSize.x), "NaN: the default");
            Assert.That(predictor.ProbeSize.y, Is.EqualTo(0f), "negative: clamped to 0");
            Assert.That(predictor.ImminentLeadTime, Is.EqualTo(fresh.ImminentLeadTime));
            Assert.That(predictor.TerminalSpeed, Is.EqualTo(0f));
            Assert.That(predictor.ValidateSettings(), Is.EqualTo(SettingsProblem.None));
        }

        [Test]
        public void TerminalSpeed_SetOnTheComponent_CapsTheFallOfThePrediction()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(20f, 1f));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 10.5f), Vector2.zero);
            AddCircle(predictor, 0.5f);
            predictor.TerminalSpeed = 4f;
            Sync();

            predictor.TryPredictLanding(out LandingPrediction capped);

            // A fall of 10 m at no more than 4 m/s takes at least 2.5 s (free fall: √(2·10/9.81) ≈ 1.43 s).
            Assert.That(capped.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(capped.Time, Is.GreaterThanOrEqualTo(2.5f));
            Assert.That(capped.ImpactVelocity.y, Is.GreaterThanOrEqualTo(-4f - 1e-3f));
        }

        [Test]
        public void Settings_BodyWithMaterial_CarriesItsMaterialForBounces()
        {
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 3f), Vector2.zero);
            CircleCollider2D circle = AddCircle(predictor, 0.5f);
            circle.sharedMaterial = new PhysicsMaterial2D { friction = 0.25f, bounciness = 0.75f };

            PredictionSettings settings = predictor.Settings;

            Assert.That(settings.BodyMaterial.Friction, Is.EqualTo(0.25f));
            Assert.That(settings.BodyMaterial.Bounciness, Is.EqualTo(0.75f));
            Assert.That(settings.Validate(), Is.EqualTo(SettingsProblem.None));
        }
    }
}
