using System.Reflection;
using NUnit.Framework;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// What moving platforms cost, counted by the twin (PhysicsCallCounter, every physics query made): a still PlatformMotion and
    /// one in another physics scene add no query; a moving one adds its sweeps, and LandingPrediction.CastCount reports every
    /// cast made (PhysicsCallCounter.Casts; a sweep that starts touching a surface also asks Collider2D.ClosestPoint, not a cast). Non-finite velocities become zero, from a script, the inspector (OnValidate) or the platform's Rigidbody2D.
    /// </summary>
    public sealed class PlatformMotionQueryTests : PhysicsWorldFixture
    {
        LandingPredictor m_Predictor;

        // A circle body falling onto wide ground; each sweep of its one collider is one query.
        void BuildFall()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(40f, 1f));
            m_Predictor = CreateBody("Body", new Vector2(0f, 5f), new Vector2(1f, 0f));
            AddCircle(m_Predictor, 0.25f);
            m_Predictor.UpdateMode = PredictionUpdateMode.Manual;
        }

        // A platform far from the flight, so no sweep of the body ever meets it where it is.
        PlatformMotion FarPlatform(Vector2 velocity)
        {
            BoxCollider2D far = CreateBox("Far", new Vector2(300f, 50f), new Vector2(2f, 1f));
            PlatformMotion motion = far.gameObject.AddComponent<PlatformMotion>();
            motion.Velocity = velocity;
            return motion;
        }

        int QueriesOfOnePrediction(out LandingPrediction prediction)
        {
            Physics2D.SyncTransforms();
            PhysicsCallCounter.Reset();
            m_Predictor.TryPredictLanding(out prediction);
            return PhysicsCallCounter.Queries;
        }

        [Test]
        public void StillPlatform_AddsNoQueries_AMovingOneAddsItsSweeps()
        {
            BuildFall();
            int alone = QueriesOfOnePrediction(out LandingPrediction baseline);
            PlatformMotion platform = FarPlatform(Vector2.zero);

            int withStill = QueriesOfOnePrediction(out LandingPrediction still);
            platform.Velocity = new Vector2(1f, 0f);
            int withMoving = QueriesOfOnePrediction(out _);

            Assert.That(baseline.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(still.Time, Is.EqualTo(baseline.Time));
            Assert.That(withStill, Is.EqualTo(alone), "a still platform is cast where it is, by the static sweeps");
            Assert.That(withMoving, Is.GreaterThan(alone), "a moving one is swept in its own frame (the counter sees it)");
        }

        [Test]
        public void PlatformInAnotherPhysicsScene_IsNotSwept()
        {
            BuildFall();
            int alone = QueriesOfOnePrediction(out _);
            PlatformMotion platform = FarPlatform(new Vector2(1f, 0f));
            OtherPhysicsScene.Place(platform.gameObject);

            int withForeign = QueriesOfOnePrediction(out _);

            Assert.That(platform.gameObject.scene.GetPhysicsScene2D(), Is.Not.EqualTo(Physics2D.defaultPhysicsScene));
            Assert.That(withForeign, Is.EqualTo(alone), "the prediction's physics scene never meets it");
        }

        [Test]
        public void CastCount_WithAMovingPlatform_EqualsTheCastsMade()
        {
            BuildFall();
            QueriesOfOnePrediction(out LandingPrediction baseline);
            int alone = PhysicsCallCounter.Casts;
            // A platform sliding under the fall line, and one elsewhere: both are swept on every cast.
            BoxCollider2D slider = CreateBox("Slider", new Vector2(-6f, 1f), new Vector2(2f, 1f));
            slider.gameObject.AddComponent<PlatformMotion>().Velocity = new Vector2(6f, 0f);
            FarPlatform(new Vector2(0f, 1f));

            QueriesOfOnePrediction(out LandingPrediction moving);
            int casts = PhysicsCallCounter.Casts;

            Assert.That(baseline.CastCount, Is.EqualTo(alone), "without movers: one cast per core cast");
            Assert.That(moving.Status, Is.EqualTo(LandingStatus.Landed));
            Assert.That(moving.CastCount, Is.EqualTo(casts), "every mover sweep is counted");
            Assert.That(moving.CastCount, Is.GreaterThan(moving.Result.CastCount), "more than the core asked for");
        }

        [Test]
        public void OnValidate_NonFiniteSerializedVelocity_BecomesZero()
        {
            PlatformMotion platform = FarPlatform(Vector2.zero);
            FieldInfo field = typeof(PlatformMotion).GetField("m_Velocity", BindingFlags.Instance | BindingFlags.NonPublic);
            field.SetValue(platform, new Vector2(float.NaN, 2f));

            Assert.That(EditorCalls.OnValidate(platform), Is.True, "PlatformMotion has OnValidate");
            Assert.That(platform.Velocity, Is.EqualTo(Vector2.zero));
        }

        [Test]
        public void EffectiveVelocity_BodyWithNonFiniteVelocity_FallsBackToTheDeclaredOne()
        {
            BoxCollider2D box = CreateBox("Lift", new Vector2(300f, 50f), new Vector2(2f, 1f));
            Rigidbody2D body = box.gameObject.AddComponent<Rigidbody2D>();
            body.bodyType = RigidbodyType2D.Kinematic;
            PlatformMotion platform = box.gameObject.AddComponent<PlatformMotion>();
            platform.Velocity = new Vector2(0f, 2f);
            body.SetLinearVelocity(new Vector2(float.NaN, 1f));

            Assert.That(float.IsNaN(body.GetLinearVelocity().x), Is.True, "the twin keeps what was set, as Unity does");
            Assert.That(platform.EffectiveVelocity, Is.EqualTo(new Vector2(0f, 2f)));
        }

        [Test]
        public void OnValidate_OnlyTheUpdateModeChanged_KeepsLastPath()
        {
            BuildFall();
            EditorCalls.OnValidate(m_Predictor);
            QueriesOfOnePrediction(out _);
            int kept = m_Predictor.LastPath.Length;
            FieldInfo field = typeof(LandingPredictor).GetField("m_Settings", BindingFlags.Instance | BindingFlags.NonPublic);
            var settings = (PredictorSettings)field.GetValue(m_Predictor);
            settings.UpdateMode = PredictionUpdateMode.EveryFixedUpdate; // as the inspector writes a field, then sends OnValidate
            field.SetValue(m_Predictor, settings);

            EditorCalls.OnValidate(m_Predictor);
            int afterModeEdit = m_Predictor.LastPath.Length;
            settings.MaxGroundAngle = 20f;
            field.SetValue(m_Predictor, settings);
            EditorCalls.OnValidate(m_Predictor);

            Assert.That(kept, Is.GreaterThan(2));
            Assert.That(afterModeEdit, Is.EqualTo(kept));
            Assert.That(m_Predictor.LastPath.Length, Is.EqualTo(0), "a path setting edited in the inspector drops it");
        }
    }
}
