using System.Numerics;

namespace Touchdown.Conformance
{
    /// <summary>The prediction side: <see cref="LandingSolver"/> with the core's <see cref="ReferenceCaster"/> over the same geometry.</summary>
    public static class Prediction
    {
        /// <summary>The fixed-step settings that reproduce the Box2D world of the scene.</summary>
        public static PredictionSettings Settings(Scene s, CollisionDetection mode)
        {
            var settings = PredictionSettings.Default;
            settings.CollisionDetection = mode;
            settings.FixedDeltaTime = s.Step;
            settings.MaxTranslationSpeed = 2f / s.Step; // stock Box2D: b2_maxTranslation = 2 m per step
            settings.ContactOffset = BodyMapping.ContactOffset;
            settings.MaxSteps = s.MaxSteps;
            settings.MaxTime = PredictionLimits.MaxPredictionTime;
            return settings;
        }

        /// <summary>Predicts the scene's landing.</summary>
        public static LandingResult Run(Scene s, ReferenceWorld world, CollisionDetection mode)
        {
            var caster = new ReferenceCaster(world, BodyMapping.Probe(s));
            var launch = new LaunchState(s.Position, s.Velocity, s.Gravity, s.GravityScale, s.Damping);
            return LandingSolver.Predict(launch, Settings(s, mode), ref caster);
        }

        /// <summary>Distance from <paramref name="p"/> to the manifold's contact set (its point, or the segment between its two points).</summary>
        public static float ToManifold(Vector2 p, in Truth t)
        {
            if (t.PointCount < 2)
                return Vector2.Distance(p, t.Point0);
            Vector2 ab = t.Point1 - t.Point0;
            float len2 = ab.LengthSquared();
            float u = len2 > 0f ? System.Math.Clamp(Vector2.Dot(p - t.Point0, ab) / len2, 0f, 1f) : 0f;
            return Vector2.Distance(p, t.Point0 + u * ab);
        }
    }
}
