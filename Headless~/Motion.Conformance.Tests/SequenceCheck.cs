using System;
using System.Numerics;
using System.Text;
using NUnit.Framework;

namespace Touchdown.Motion.Conformance.Tests
{
    /// <summary>
    /// The comparison every conformance scene makes: contact k of the predicted sequence is resolved within one step of the
    /// engine's k-th BeginContact, with the body within 2 cm of where the engine has it then; when the steps agree, also
    /// the velocity after (2 % of the impact speed + 0.02 m/s) and the position at the end of that step (2 cm).
    /// </summary>
    public static class SequenceCheck
    {
        /// <summary>The 2 cm the issue allows for a contact's place.</summary>
        public const float PlaceTolerance = 0.02f;

        /// <summary>Velocity after a contact: this share of the impact speed plus <see cref="AbsoluteVelocityTolerance"/> (float rounding, the TOI root finder's tolerance).</summary>
        public const float RelativeVelocityTolerance = 0.02f;

        /// <summary>See <see cref="RelativeVelocityTolerance"/> (m/s).</summary>
        public const float AbsoluteVelocityTolerance = 0.02f;

        /// <summary>Runs the engine and the prediction and compares up to <paramref name="contacts"/> contacts.</summary>
        public static void AssertMatchesEngine(ConformanceScene scene, int contacts, int engineSteps)
        {
            EngineRecord engine = scene.RunEngine(engineSteps);
            var predicted = new BounceContact[contacts];
            BounceResult result = scene.Predict(predicted, contacts, engineSteps * ConformanceScene.Step);
            string log = Describe(scene, engine, predicted, result);

            Assert.That(result.Count, Is.GreaterThan(0), log);
            Assert.That(engine.Contacts.Count, Is.GreaterThanOrEqualTo(result.Count), log);
            for (int k = 0; k < result.Count; k++)
            {
                BounceContact p = predicted[k];
                EngineContact e = engine.Contacts[k];
                float place = Vector2.Distance(p.ResolvedPosition, e.CenterOfMass);
                bool sameStep = p.ResolvedStep == e.Step;
                float velocityError = sameStep ? Vector2.Distance(p.VelocityAfter, engine.Velocities[e.Step]) : 0f;
                float after = sameStep ? Vector2.Distance(p.PositionAfter, engine.Positions[e.Step]) : 0f;
                float speed = p.Contact.ImpactVelocity.Length();
                SequenceReport.Record(p.ResolvedStep - e.Step, place, after, speed > 0f ? velocityError / speed : 0f);
                Assert.That(p.ResolvedStep, Is.EqualTo(e.Step).Within(1), $"contact {k + 1} step\n{log}");
                Assert.That(place, Is.LessThanOrEqualTo(PlaceTolerance), $"contact {k + 1} body position\n{log}");
                if (!sameStep)
                    continue; // a step apart the velocities differ by one step of gravity: the place check above is the claim
                float tolerance = RelativeVelocityTolerance * speed + AbsoluteVelocityTolerance;
                Assert.That(velocityError, Is.LessThanOrEqualTo(tolerance), $"contact {k + 1} velocity after\n{log}");
                Assert.That(after, Is.LessThanOrEqualTo(PlaceTolerance), $"contact {k + 1} position after\n{log}");
            }
        }

        static string Describe(ConformanceScene scene, EngineRecord engine, BounceContact[] contacts, BounceResult result)
        {
            var text = new StringBuilder();
            text.AppendLine(scene.ToString());
            text.AppendLine($"predicted: {result.Status}, {result.Count} contacts");
            for (int k = 0; k < result.Count; k++)
            {
                BounceContact c = contacts[k];
                text.AppendLine($"  P{k + 1}: touch step {c.Contact.Step} t {c.Contact.Time:F4} resolved step {c.ResolvedStep} toi {c.TimeOfImpact} " +
                    $"at {Fmt(c.ResolvedPosition)} v {Fmt(c.Contact.ImpactVelocity)} -> {Fmt(c.VelocityAfter)} after {Fmt(c.PositionAfter)} bounced {c.Bounced}");
            }
            for (int k = 0; k < Math.Min(engine.Contacts.Count, 4); k++)
            {
                EngineContact e = engine.Contacts[k];
                text.AppendLine($"  E{k + 1}: step {e.Step} body {Fmt(e.CenterOfMass)} point {Fmt(e.Point)} " +
                    $"v before {Fmt(engine.Velocities[e.Step - 1])} after {Fmt(engine.Velocities[e.Step])} pos after {Fmt(engine.Positions[e.Step])}");
            }
            return text.ToString();
        }

        static string Fmt(Vector2 v) => $"({v.X:F4}, {v.Y:F4})";
    }
}
