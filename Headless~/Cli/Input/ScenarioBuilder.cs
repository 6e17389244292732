using System.Collections.Generic;
using System.Numerics;

namespace Touchdown.Cli
{
    /// <summary>
    /// Checks a deserialized <see cref="ScenarioModel"/> against the core's limits and builds the <see cref="Scenario"/> the
    /// commands run, with the defaults of absent fields taken from the core (<see cref="PredictionSettings.Default"/>,
    /// <see cref="LaunchState"/>). Every problem names its JSON path under <c>scenarios[i]</c>.
    /// </summary>
    internal static class ScenarioBuilder
    {
        /// <summary>Gravity scale and damping of a plain Rigidbody2D: the core's <see cref="LaunchState"/> defaults.</summary>
        static readonly LaunchState s_PlainBody = new LaunchState(Vector2.Zero, Vector2.Zero, Vector2.Zero);

        public static Scenario Build(ScenarioModel m, int index)
        {
            string path = JsonPathText.Index("scenarios", index);
            PredictionSettings defaults = PredictionSettings.Default;
            var s = new Scenario { Index = index, Name = m.Name, Description = m.Description, Gravity = m.Gravity };
            if (s.Name.Length == 0) throw new InputException(At(path, "name"), "expected a non-empty name");
            s.FixedDeltaTime = Range.Check(m.FixedDeltaTime, At(path, "fixedDeltaTime"), PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep, "a time step (seconds)");
            s.Body = BodyBuilder.Build(Required(m.Body, At(path, "body"), typeof(BodyModel)), At(path, "body"), s_PlainBody);
            string terrainPath = At(path, "terrain");
            if (m.Terrain == null) throw new InputException(terrainPath, "expected " + JsonErrors.Words(typeof(List<TerrainModel>)) + ", got null");
            for (int i = 0; i < m.Terrain.Count; i++)
            {
                string at = JsonPathText.Index(terrainPath, i);
                s.Terrain.Add(TerrainBuilder.Build(Required(m.Terrain[i], at, typeof(TerrainModel)), at));
            }
            PredictorModel predictor = Required(m.Predictor, At(path, "predictor"), typeof(PredictorModel));
            string predictorPath = At(path, "predictor");
            s.TimeStep = Range.Check(predictor.TimeStep, At(predictorPath, "timeStep"), PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep, "a time step (seconds)");
            s.MaxSteps = predictor.MaxSteps;
            if (s.MaxSteps < PredictionLimits.MinSteps || s.MaxSteps > PredictionLimits.MaxSteps)
                throw new InputException(At(predictorPath, "maxSteps"), "expected an integer in [" + Range.Format(PredictionLimits.MinSteps) + ", "
                    + Range.Format(PredictionLimits.MaxSteps) + "], got " + Range.Format(s.MaxSteps));
            s.Bounces = predictor.Bounces ?? 0;
            if (s.Bounces < 0 || s.Bounces > BounceSettings.MaxContactsLimit - 1)
                throw new InputException(At(predictorPath, "bounces"), "expected an integer in [0, " + Range.Format(BounceSettings.MaxContactsLimit - 1)
                    + "], got " + Range.Format(s.Bounces));
            if (m.Target != null) s.Target = TargetBuilder.Build(m.Target, At(path, "target"));
            // Without maxTime only maxSteps limits the search: the core's longest window.
            s.MaxTime = PredictionLimits.MaxPredictionTime;
            if (predictor.MaxTime.HasValue)
            {
                s.MaxTime = Range.Check(predictor.MaxTime.Value, At(predictorPath, "maxTime"), 0f, PredictionLimits.MaxPredictionTime, "a duration (seconds)");
                if (s.MaxTime == 0f) throw new InputException(At(predictorPath, "maxTime"), "expected a positive duration (seconds), got 0");
            }
            s.ContactOffset = Range.Check(m.ContactOffset ?? defaults.ContactOffset, At(path, "contactOffset"), 0f, PredictionLimits.MaxContactOffset, "a contact offset (world units)");
            s.MaxTranslationSpeed = Range.Check(m.MaxTranslationSpeed ?? defaults.MaxTranslationSpeed, At(path, "maxTranslationSpeed"),
                PredictionLimits.MinTranslationSpeed, float.MaxValue, "a speed (world units per second)");
            s.MaxGroundAngle = Range.Check(m.MaxGroundAngle ?? defaults.MaxGroundAngle, At(path, "maxGroundAngle"), 0f, PredictionLimits.MaxGroundAngle, "an angle (degrees)");
            return s;
        }

        /// <summary><paramref name="value"/>, or a problem when the file wrote <c>null</c> for it.</summary>
        public static T Required<T>(T value, string path, System.Type model) where T : class
        {
            if (value == null) throw new InputException(path, "expected " + JsonErrors.Words(model) + " (an object), got null");
            return value;
        }

        static string At(string path, string field) => JsonPathText.Member(path, field);
    }
}
