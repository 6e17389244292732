using NUnit.Framework;
using UnityEngine;
using NVector2 = System.Numerics.Vector2;

namespace Touchdown.Tests
{
    /// <summary>
    /// The controller hook from the component (<see cref="LandingPredictor.TryPredictLanding{THook}(ref THook, out LandingPrediction)"/>):
    /// a constant wind added to gravity, checked against an independent recurrence of Box2D's step (velocity first, then
    /// position) written out here, with a ray probe so that the landing is where the recurrence's chord crosses the ground.
    /// </summary>
    public sealed class LandingPredictorHookTests : PhysicsWorldFixture
    {
        static readonly Vector2 k_Wind = new Vector2(3f, 0f);   // world units per second², along +x
        static readonly Vector2 k_Start = new Vector2(0f, 3f);
        static readonly Vector2 k_Launch = new Vector2(1f, 4f);

        struct Wind : IAccelerationHook
        {
            public NVector2 Acceleration;
            public int Calls;

            public NVector2 GetAcceleration(float time, NVector2 position, NVector2 velocity)
            {
                Calls++;
                return Acceleration;
            }
        }

        // Box2D 2.4.1 (b2_island.cpp): v += h·(g + a), then p += h·v. The first step whose chord reaches y = 0 is the landing
        // step n; the ray crosses the ground at the fraction f of that chord, so t = (n − 1 + f)·h.
        static void Recurrence(Vector2 start, Vector2 velocity, Vector2 acceleration, out int step, out Vector2 point, out float time)
        {
            double px = start.x, py = start.y, vx = velocity.x, vy = velocity.y;
            double ax = acceleration.x, ay = acceleration.y + Gravity.y, h = Step;
            for (int n = 1; n <= MaxSimulatedSteps; n++)
            {
                vx += h * ax;
                vy += h * ay;
                double nx = px + h * vx, ny = py + h * vy;
                if (ny <= 0.0)
                {
                    double f = py / (py - ny);
                    step = n;
                    point = new Vector2((float)(px + f * (nx - px)), 0f);
                    time = (float)((n - 1 + f) * h);
                    return;
                }
                px = nx;
                py = ny;
            }
            step = 0;
            point = Vector2.zero;
            time = float.NaN;
        }

        LandingPredictor CreateRayBody()
        {
            CreateBox("Ground", new Vector2(0f, -0.5f), new Vector2(60f, 1f));
            LandingPredictor predictor = CreateBody("Body", k_Start, k_Launch);
            predictor.CastShape = CastShape.Ray;
            Sync();
            return predictor;
        }

        [Test]
        public void TryPredictLandingWithHook_ConstantWind_MatchesTheRecurrence()
        {
            LandingPredictor predictor = CreateRayBody();
            Recurrence(k_Start, k_Launch, k_Wind, out int step, out Vector2 point, out float time);
            var wind = new Wind { Acceleration = new NVector2(k_Wind.x, k_Wind.y) };

            bool landed = predictor.TryPredictLanding(ref wind, out LandingPrediction prediction);

            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(wind.Calls, Is.GreaterThanOrEqualTo(step), "the hook is called by ref, once per step searched");
            // The contact skin (Physics2D.defaultContactOffset, 0.01) may move the touch by less than one step along the chord.
            Assert.That(prediction.Time, Is.EqualTo(time).Within(Step));
            float chord = System.Math.Abs(k_Launch.x + k_Wind.x * time) * Step;
            Assert.That(prediction.Point.x, Is.EqualTo(point.x).Within(chord));
            Assert.That(predictor.LastPrediction.Time, Is.EqualTo(prediction.Time), "a body prediction: LastPrediction follows");
            Assert.That(predictor.LastPath.Length, Is.GreaterThan(step), "and so does LastPath");
        }

        [Test]
        public void TryPredictLandingWithHook_ConstantWind_LandsWhereTheWindCarriesTheBody()
        {
            LandingPredictor predictor = CreateRayBody();
            Recurrence(k_Start, k_Launch, Vector2.zero, out _, out Vector2 calm, out _);
            Recurrence(k_Start, k_Launch, k_Wind, out _, out Vector2 windy, out _);
            var wind = new Wind { Acceleration = new NVector2(k_Wind.x, k_Wind.y) };

            predictor.TryPredictLanding(out LandingPrediction without);
            predictor.TryPredictLanding(ref wind, out LandingPrediction with);

            // ½·3·t² at t ≈ 1.2 s: the wind carries the landing some two metres further, which the plain prediction misses.
            Assert.That(windy.x - calm.x, Is.GreaterThan(1.5f));
            Assert.That(without.Point.x, Is.EqualTo(calm.x).Within(0.1f));
            Assert.That(with.Point.x, Is.EqualTo(windy.x).Within(0.1f));
        }

        [Test]
        public void TryPredictLandingWithHook_ExplicitLaunch_MatchesTheRecurrenceAndKeepsLastPrediction()
        {
            LandingPredictor predictor = CreateRayBody();
            var launch = new Vector2(-2f, 5f);
            Recurrence(k_Start, launch, k_Wind, out _, out Vector2 point, out float time);
            var wind = new Wind { Acceleration = new NVector2(k_Wind.x, k_Wind.y) };
            var arc = new Vector3[512];

            bool landed = predictor.TryPredictLanding(k_Start, launch, ref wind, out LandingPrediction prediction, arc, out int count);

            Assert.That(landed, Is.True, $"status {prediction.Status}");
            Assert.That(prediction.Time, Is.EqualTo(time).Within(Step));
            Assert.That(prediction.Point.x, Is.EqualTo(point.x).Within(0.1f));
            Assert.That(count, Is.GreaterThan(2));
            Assert.That(prediction.PathTruncated, Is.False);
            Assert.That(predictor.LastPrediction.Status, Is.EqualTo(LandingStatus.None), "a hypothetical launch leaves LastPrediction alone");
        }

        [Test]
        public void TryPredictLandingWithHook_AnalyticModel_IsInvalidSettings()
        {
            LandingPredictor predictor = CreateRayBody();
            predictor.Model = MotionModel.Analytic;
            var wind = new Wind { Acceleration = new NVector2(k_Wind.x, k_Wind.y) };

            bool landed = predictor.TryPredictLanding(ref wind, out LandingPrediction prediction);

            Assert.That(landed, Is.False);
            Assert.That(prediction.Status, Is.EqualTo(LandingStatus.InvalidSettings));
            Assert.That(wind.Calls, Is.EqualTo(0));
        }
    }
}
