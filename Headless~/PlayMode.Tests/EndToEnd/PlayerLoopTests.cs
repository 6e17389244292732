using System.Collections;
using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// A character jumping around a twin level under the player loop (SimulationMode2D.FixedUpdate, the predictor refreshing every
    /// FixedUpdate): the prediction made at take-off names the engine's landing step, LandingImminent fires once per flight, and
    /// TimeToLand counts down with the physics clock.
    /// </summary>
    public sealed class PlayerLoopTests
    {
        const float k_Step = 0.02f;

        sealed class Level
        {
            public LandingPredictor Predictor;
            public Jumper Jumper;
            public ContactRecorder Contacts;
            public Collider2D Ground, Platform;
        }

        static Level Build()
        {
            var level = new Level();
            var ground = new GameObject("Ground");
            ground.transform.position = new Vector3(0f, -0.5f, 0f);
            BoxCollider2D box = ground.AddComponent<BoxCollider2D>();
            box.size = new Vector2(20f, 1f);
            level.Ground = box;
            var platform = new GameObject("Platform");
            platform.transform.position = new Vector3(0f, 1f, 0f);
            BoxCollider2D step = platform.AddComponent<BoxCollider2D>();
            step.size = new Vector2(2f, 0.4f);
            level.Platform = step;
            var character = new GameObject("Character");
            character.transform.position = new Vector3(-4f, 0.9f, 0f);
            Rigidbody2D body = character.AddComponent<Rigidbody2D>();
            body.freezeRotation = true;
            CapsuleCollider2D capsule = character.AddComponent<CapsuleCollider2D>();
            capsule.size = new Vector2(0.5f, 1.6f);
            level.Predictor = character.AddComponent<LandingPredictor>();
            level.Jumper = character.AddComponent<Jumper>();
            level.Contacts = character.AddComponent<ContactRecorder>();
            return level;
        }

        [Test]
        public void JumpingCharacter_PredictionAtTakeOff_NamesTheEnginesLandingStep()
        {
            Level level = Build();
            var takeOffs = new List<(int Step, LandingPrediction Prediction)>();
            int jumps = 0;
            PlayerLoop.AfterFixedStep += () =>
            {
                level.Contacts.CurrentStep = PlayerLoop.FixedStepCount + 1;
                if (level.Jumper.Jumps != jumps)
                {
                    jumps = level.Jumper.Jumps;
                    takeOffs.Add((PlayerLoop.FixedStepCount, level.Predictor.LastPrediction));
                }
            };
            PlayerLoop.Frames(600);

            Assert.That(takeOffs.Count, Is.GreaterThanOrEqualTo(5), "jumps in 12 s");
            int compared = 0;
            foreach (var (step, prediction) in takeOffs)
            {
                ContactRecorder.Entry landing = level.Contacts.Entries.Find(e => e.Step > step + 1);
                if (landing.Other == null)
                    continue; // the run ended mid-flight
                compared++;
                Assert.That(prediction.Status, Is.EqualTo(LandingStatus.Landed), $"take-off at step {step}");
                Assert.That(prediction.Collider, Is.SameAs(landing.Other), $"take-off at step {step}");
                // The prediction ran in FixedUpdate of step S, from the state before S's physics: its Step i is the i-th physics
                // step from there, S + i − 1, and the engine's Enter comes during that step.
                Assert.That(landing.Step, Is.EqualTo(step + prediction.Step - 1), $"take-off in step {step}, predicted step {prediction.Step}");
            }
            Assert.That(compared, Is.GreaterThanOrEqualTo(4));
            Assert.That(level.Contacts.Entries.Exists(e => e.Other == level.Platform), Is.True, "some jumps land on the platform");
        }

        [Test]
        public void JumpingCharacter_LandingImminent_FiresOncePerFlight()
        {
            Level level = Build();
            level.Predictor.ImminentLeadTime = 0.1f;
            var fired = new List<int>();
            level.Predictor.LandingImminent += p => fired.Add(PlayerLoop.FixedStepCount + 1);
            var takeOffs = new List<int>();
            int jumps = 0;
            PlayerLoop.AfterFixedStep += () =>
            {
                level.Contacts.CurrentStep = PlayerLoop.FixedStepCount + 1;
                if (level.Jumper.Jumps != jumps)
                {
                    jumps = level.Jumper.Jumps;
                    takeOffs.Add(PlayerLoop.FixedStepCount);
                }
            };
            PlayerLoop.Frames(600);

            int flights = 0;
            for (int i = 0; i + 1 < takeOffs.Count; i++)
            {
                int from = takeOffs[i], to = takeOffs[i + 1];
                int count = fired.FindAll(s => s > from && s <= to).Count;
                Assert.That(count, Is.EqualTo(1), $"flight from step {from} to the next take-off at {to}");
                flights++;
            }
            Assert.That(flights, Is.GreaterThanOrEqualTo(4));
        }

        [UnityTest]
        public IEnumerator JumpingCharacter_TimeToLand_CountsDownWithThePhysicsClock()
        {
            Level level = Build();
            level.Jumper.RestSteps = 1000; // stand still: the test jumps once itself
            yield return new WaitForFixedUpdate();
            yield return new WaitForFixedUpdate();
            level.Predictor.Body.SetLinearVelocity(new Vector2(1f, 6f));
            var samples = new List<(double Time, float TimeToLand, int Step)>();
            for (int frame = 0; frame < 200 && level.Contacts.Entries.Count < 2; frame++)
            {
                yield return null; // one frame: one fixed step, then Update
                samples.Add((Time.timeAsDouble, level.Predictor.TimeToLand, level.Predictor.LastPrediction.Step));
            }

            Assert.That(samples.Count, Is.GreaterThan(20));
            int checkedFrames = 0;
            for (int i = 1; i < samples.Count; i++)
            {
                if (samples[i].TimeToLand <= 0f || samples[i - 1].TimeToLand <= 0f || float.IsInfinity(samples[i - 1].TimeToLand))
                    continue;
                double elapsed = samples[i].Time - samples[i - 1].Time;
                Assert.That(elapsed, Is.EqualTo(k_Step).Within(1e-6), "one fixed step per frame");
                Assert.That(samples[i - 1].TimeToLand - samples[i].TimeToLand, Is.EqualTo(elapsed).Within(1e-4),
                    $"frame {i}: time to land fell by the physics time that passed");
                checkedFrames++;
            }
            Assert.That(checkedFrames, Is.GreaterThan(20));
        }
    }
}
