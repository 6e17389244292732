using System;
using System.Numerics;
using CsCheck;

namespace Touchdown.Properties
{
    /// <summary>
    /// Generators for whole predictions. Every field is mostly ordinary and, a few percent of the time, an edge value
    /// (<see cref="EdgeValues"/>) or a documented limit and its neighbouring floats, so about half the queries are
    /// valid and the rest exercise every rejection path. Step limits include 0, 1 and <see cref="PredictionLimits.MaxSteps"/>;
    /// full-size runs (100 000 steps at Δt = 1e-4 over 600 s) are rare to keep the suite fast.
    /// </summary>
    public static class QueryGen
    {
        /// <summary>Percent of draws per field taken from the edge classes.</summary>
        const int k_Edge = 3;

        static Gen<Vector2> Vec(Gen<float> x, Gen<float> y) => Gen.Select(x, y, (a, b) => new Vector2(a, b));

        static readonly Gen<float> s_Step = EdgeValues.Mixed(
            EdgeValues.Pick((3, Gen.OneOf(0.02f, 1f / 60f, 0.01f, 0.05f)), (2, Gen.Float[0.002f, 0.1f])),
            k_Edge, PredictionLimits.MinTimeStep, PredictionLimits.MaxTimeStep);

        static readonly Gen<int> s_MaxSteps = EdgeValues.Pick(
            (60, Gen.Int[1, 400]), (8, Gen.Int[401, 3000]), (3, Gen.Const(0)), (5, Gen.Const(1)), (3, Gen.Const(2)),
            (1, Gen.Const(PredictionLimits.MaxSteps)), (1, Gen.Const(PredictionLimits.MaxSteps + 1)), (1, Gen.Const(-1)),
            (1, Gen.OneOf(int.MinValue, int.MaxValue)));

        static readonly Gen<MotionModel> s_Model = Gen.Frequency(
            (32, MotionModel.FixedStep), (32, MotionModel.Analytic), (32, MotionModel.Paper), (1, (MotionModel)3), (1, (MotionModel)(-1)));

        /// <summary>Settings: all three models, steps at and beyond the limits, random controller tweaks.</summary>
        public static readonly Gen<PredictionSettings> Settings = Gen.Select(
            Gen.Select(s_Model, s_Step, s_Step, s_MaxSteps),
            Gen.Select(
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(10f)), (2, Gen.Float[0.05f, 20f])), k_Edge, 0f, PredictionLimits.MaxPredictionTime),
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(0.01f)), (2, Gen.Float[0f, 0.05f])), k_Edge, 0f, PredictionLimits.MaxContactOffset),
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(100f)), (2, Gen.Float[1f, 200f]), (1, Gen.Const(float.PositiveInfinity))), k_Edge, PredictionLimits.MinTranslationSpeed),
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(45f)), (2, Gen.Float[0f, 89f])), k_Edge, 0f, PredictionLimits.MaxGroundAngle)),
            Gen.Select(
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(1e-4f)), (2, Gen.Float[1e-5f, 1e-2f])), k_Edge, PredictionLimits.MinRefinementTolerance, PredictionLimits.MaxRefinementTolerance),
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(float.PositiveInfinity)), (2, Gen.Float[0.5f, 60f])), k_Edge, 0f),
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(1f)), (2, Gen.Float[0f, 4f])), k_Edge, 0f, PredictionLimits.MaxGravityMultiplier),
                EdgeValues.Mixed(EdgeValues.Pick((3, Gen.Const(1f)), (2, Gen.Float[0f, 4f])), k_Edge, 0f, PredictionLimits.MaxGravityMultiplier)),
            (a, b, c) => new PredictionSettings
            {
                Model = a.Item1, FixedDeltaTime = a.Item2, TimeStep = a.Item3, MaxSteps = a.Item4,
                MaxTime = b.Item1, ContactOffset = b.Item2, MaxTranslationSpeed = b.Item3, MaxGroundAngle = b.Item4,
                RefinementTolerance = c.Item1, TerminalSpeed = c.Item2, RiseGravityMultiplier = c.Item3, FallGravityMultiplier = c.Item4,
                MaxContacts = PredictionSettings.Default.MaxContacts, BounceThreshold = PredictionSettings.Default.BounceThreshold,
                BodyMaterial = PredictionSettings.Default.BodyMaterial,
            });

        static readonly Gen<Vector2> s_Gravity = EdgeValues.Pick(
            (40, Gen.Const(new Vector2(0f, -9.81f))),
            (25, Gen.Select(Gen.Float[0f, 6.2831853f], Gen.Float[0.5f, 40f], (a, m) => new Vector2(m * MathF.Cos(a), m * MathF.Sin(a)))),
            (5, Gen.Const(Vector2.Zero)),
            (5, Gen.Const(new Vector2(0f, 9.81f))),
            (5, Vec(EdgeValues.Mixed(Gen.Float[-30f, 30f], 30, PredictionLimits.MaxAcceleration), EdgeValues.Mixed(Gen.Float[-30f, 30f], 30, -PredictionLimits.MaxAcceleration))));

        /// <summary>Launch states: ordinary throws, zero velocity, zero and opposite gravity, and edge values in every field.</summary>
        public static readonly Gen<LaunchState> Launch = Gen.Select(
            Vec(EdgeValues.Mixed(Gen.Float[-100f, 100f], k_Edge, PredictionLimits.MaxCoordinate, -PredictionLimits.MaxCoordinate),
                EdgeValues.Mixed(Gen.Float[-100f, 100f], k_Edge, PredictionLimits.MaxCoordinate, -PredictionLimits.MaxCoordinate)),
            EdgeValues.Pick((5, Gen.Const(Vector2.Zero)), (95, Vec(
                EdgeValues.Mixed(Gen.Float[-30f, 30f], k_Edge, PredictionLimits.MaxSpeed, -PredictionLimits.MaxSpeed),
                EdgeValues.Mixed(Gen.Float[-30f, 30f], k_Edge, PredictionLimits.MaxSpeed, -PredictionLimits.MaxSpeed)))),
            s_Gravity,
            EdgeValues.Mixed(EdgeValues.Pick((5, Gen.Const(1f)), (3, Gen.Float[-3f, 3f]), (1, Gen.Const(0f))), k_Edge),
            EdgeValues.Mixed(EdgeValues.Pick((5, Gen.Const(0f)), (3, Gen.Float[0f, 5f])), k_Edge, 0f, PredictionLimits.MaxLinearDamping),
            (p, v, g, scale, damping) => new LaunchState(p, v, g, scale, damping));

        static readonly Gen<Vector2> s_HookAcceleration =
            Vec(EdgeValues.Mixed(Gen.Float[-20f, 20f], 20), EdgeValues.Mixed(Gen.Float[-20f, 20f], 20));

        static readonly Gen<CasterChoice> s_Caster = Gen.Frequency(
            (48, CasterChoice.SegmentTest), (50, CasterChoice.Reference), (2, CasterChoice.Unsupported));

        /// <summary>Any query: about 10% of them pass a constant acceleration hook, half use the reference caster with a random probe.</summary>
        public static readonly Gen<Query> Any =
            from launch in Launch
            from settings in Settings
            from longRun in Gen.Int[0, 499]
            from hook in Gen.Int[0, 9]
            from hookAcceleration in s_HookAcceleration
            from caster in s_Caster
            from scene in SceneGen.Around(SceneGen.CentreOf(launch), SceneGen.DownOf(launch))
            from probe in SceneGen.Probe(scene.Scale)
            select new Query
            {
                Launch = launch,
                Settings = longRun == 0 ? LongRun(settings) : settings,
                UseHook = hook == 0,
                HookAcceleration = hookAcceleration,
                Caster = caster,
                Scene = scene.Scene,
                Probe = probe,
            };

        /// <summary>The largest search the limits allow: <see cref="PredictionLimits.MaxSteps"/> steps of the smallest step over the longest time.</summary>
        /// <param name="settings">Settings to stretch (other fields are kept).</param>
        /// <returns>The stretched settings.</returns>
        public static PredictionSettings LongRun(PredictionSettings settings)
        {
            settings.MaxSteps = PredictionLimits.MaxSteps;
            settings.MaxTime = PredictionLimits.MaxPredictionTime;
            settings.FixedDeltaTime = PredictionLimits.MinTimeStep;
            settings.TimeStep = PredictionLimits.MinTimeStep;
            return settings;
        }
    }
}
