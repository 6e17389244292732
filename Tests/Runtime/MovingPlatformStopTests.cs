using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests
{
    /// <summary>
    /// Where within its step the engine stops a continuous body that meets a Kinematic platform moving up and sideways (its
    /// time of impact), against the prediction's time. The engine's stop is read from the body after that step: Box2D's TOI
    /// phase puts the body at the pose of fraction α of the step, solves the contact there (a sticky body takes the
    /// platform's sideways speed) and moves it on for the rest of the step, so x_end = x_start + α·h·v_x + (1 − α)·h·v'_x
    /// with v_x the step's and v'_x the solved horizontal velocity; the normal is vertical, so the contact's position
    /// correction leaves x alone. The prediction must measure the approach in the platform's frame (the caster's surface
    /// velocity): in the world frame the platform's rise would be missed and the stop put up to several hundredths of the
    /// step early. Compiled headless; run in Unity (PlayMode).
    /// </summary>
    public sealed class MovingPlatformStopTests : PhysicsWorldFixture
    {
        const double k_LinearSlop = 0.005; // Box2D's b2_linearSlop, compiled into the engine
        const double k_FractionRounding = 1e-4; // of the step: float rounding of x (~10⁻⁷ m) over h·|v'_x − v_x| (≥ 0.05 m)

        [TestCase(3f, 5f, 0.6f)]
        [TestCase(-2.5f, 3f, 1.2f)]
        [TestCase(4f, 8f, 0.3f)]
        public void TryPredictLanding_OntoAKinematicPlatformMovingUpAndSideways_StopsWhereTheEngineDoes(float ux, float uy, float height)
        {
            BoxCollider2D platform = CreateBox("Platform", new Vector2(0f, -0.5f), new Vector2(30f, 1f));
            platform.sharedMaterial = new PhysicsMaterial2D("Sticky") { friction = 1f, bounciness = 0f };
            Rigidbody2D lift = platform.gameObject.AddComponent<Rigidbody2D>();
            lift.bodyType = RigidbodyType2D.Kinematic;
            lift.SetLinearVelocity(new Vector2(ux, uy));
            LandingPredictor predictor = CreateBody("Body", new Vector2(0f, 0.25f + height), Vector2.zero);
            predictor.Body.collisionDetectionMode = CollisionDetectionMode2D.Continuous;
            BoxCollider2D feet = predictor.gameObject.AddComponent<BoxCollider2D>();
            feet.size = new Vector2(0.5f, 0.5f);
            feet.sharedMaterial = new PhysicsMaterial2D("Sticky") { friction = 1f, bounciness = 0f };
            Sync();

            Assert.That(predictor.TryPredictLanding(out LandingPrediction prediction), Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Collider, Is.SameAs(platform));
            int n = prediction.Step;
            double predicted = prediction.Time / Step - (n - 1);
            Assert.That(predicted, Is.GreaterThan(0.0).And.LessThan(1.0), $"a time-of-impact stop inside step {n} (t = {prediction.Time:R})");

            Rigidbody2D body = predictor.Body;
            for (int call = 1; call < n; call++)
                Physics2D.Simulate(Step);
            Assert.That(feet.IsTouching(platform), Is.False, $"not yet touching after step {n - 1}");
            float before = body.position.x, vx = body.GetLinearVelocity().x;
            double vy = body.GetLinearVelocity().y + Gravity.y * Step; // the step's own vertical velocity
            Physics2D.Simulate(Step);
            Assert.That(feet.IsTouching(platform), Is.True, $"touching after step {n}");
            float after = body.position.x, solved = body.GetLinearVelocity().x;
            Assert.That(System.Math.Abs(solved - vx), Is.GreaterThan(0.5f * System.Math.Abs(ux)), $"friction carried the body sideways ({vx} → {solved} m/s)");

            double engine = (after - before - (double)Step * solved) / ((double)Step * (vx - solved));
            // b2TimeOfImpact stops its root search once the separation is within its tolerance (slop/4) of the target, so
            // the engine's own stop is uncertain by that over the closing speed in the platform's frame, a few thousandths
            // of the step here; a world-frame closing speed (a quarter to a half of it here) backs off several times more.
            double closing = (uy - vy) * Step;
            double tolerance = 0.25 * k_LinearSlop / closing + k_FractionRounding;
            TestContext.WriteLine($"step {n}: predicted {predicted:R}, engine {engine:R}, tolerance {tolerance:R}");
            Assert.That(predicted, Is.EqualTo(engine).Within(tolerance),
                $"stop fraction of step {n}: predicted {predicted:R}, engine {engine:R} (x {before:R} → {after:R}, v_x {vx:R} → {solved:R})");
        }
    }
}
