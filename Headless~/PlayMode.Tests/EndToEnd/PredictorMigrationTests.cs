using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// Predictors saved with 0.1.0 keep their settings: a LandingPredictor written in 0.1.0's layout (the eighteen settings as
    /// fields of the component) loads through the twin's scene loader, which calls OnAfterDeserialize as Unity does, with those
    /// values in its properties; the current layout (m_Settings) loads unchanged whatever the legacy fields hold; a document with
    /// neither gets the defaults. The expected values are the ones written in the file.
    /// </summary>
    public sealed class PredictorMigrationTests
    {
        const string k_ProbeGuid = "fedcba9876543210fedcba9876543210";
        string m_Root;

        /// <summary>Records what its OnAfterDeserialize saw: the loader calls it after writing the fields, before Awake.</summary>
        public sealed class CallbackProbe : MonoBehaviour, ISerializationCallbackReceiver
        {
            [SerializeField] float m_Speed = 1f;
            public float SpeedAtCallback = float.NaN;
            public int Callbacks;
            public bool AwokeBeforeCallback;
            bool m_Awoke;

            void Awake() => m_Awoke = true;

            void ISerializationCallbackReceiver.OnBeforeSerialize() { }

            void ISerializationCallbackReceiver.OnAfterDeserialize()
            {
                Callbacks++;
                SpeedAtCallback = m_Speed;
                AwokeBeforeCallback = m_Awoke;
            }
        }

        // One setting: its 0.1.0 key, its key in m_Settings, the value written in the file, the property that reads it and the
        // value that property must give.
        sealed class Setting
        {
            public readonly string Key, SettingsKey, Yaml;
            public readonly Func<LandingPredictor, object> Read;
            public readonly object Expected;

            public Setting(string key, string settingsKey, string yaml, Func<LandingPredictor, object> read, object expected)
            {
                Key = key;
                SettingsKey = settingsKey;
                Yaml = yaml;
                Read = read;
                Expected = expected;
            }
        }

        // Every setting away from its default, inside its documented range.
        static readonly Setting[] k_Saved =
        {
            new Setting("m_MotionModel", "Model", " 1", p => p.Model, MotionModel.Analytic),
            new Setting("m_TimeStep", "TimeStep", " 0.01", p => p.TimeStep, 0.01f),
            new Setting("m_MaxSteps", "MaxSteps", " 250", p => p.MaxSteps, 250),
            new Setting("m_MaxTime", "MaxTime", " 4", p => p.MaxTime, 4f),
            new Setting("m_TerminalSpeed", "TerminalSpeed", " 12", p => p.TerminalSpeed, 12f),
            new Setting("m_RiseGravityMultiplier", "RiseGravityMultiplier", " 0.8", p => p.RiseGravityMultiplier, 0.8f),
            new Setting("m_FallGravityMultiplier", "FallGravityMultiplier", " 2.5", p => p.FallGravityMultiplier, 2.5f),
            new Setting("m_GroundLayers", "GroundLayers", "\n{0}  serializedVersion: 2\n{0}  m_Bits: 768", p => p.GroundLayers.value, 768),
            new Setting("m_CastShape", "CastShape", " 1", p => p.CastShape, CastShape.Circle),
            new Setting("m_ProbeOffset", "ProbeOffset", " {{x: 0.25, y: -0.75}}", p => p.ProbeOffset, new Vector2(0.25f, -0.75f)),
            new Setting("m_ProbeRadius", "ProbeRadius", " 0.3", p => p.ProbeRadius, 0.3f),
            new Setting("m_ProbeSize", "ProbeSize", " {{x: 0.6, y: 1.4}}", p => p.ProbeSize, new Vector2(0.6f, 1.4f)),
            new Setting("m_CapsuleDirection", "CapsuleDirection", " 1", p => p.CapsuleDirection, CapsuleDirection2D.Horizontal),
            new Setting("m_MaxGroundAngle", "MaxGroundAngle", " 30", p => p.MaxGroundAngle, 30f),
            new Setting("m_IncludeTriggers", "IncludeTriggers", " 1", p => p.IncludeTriggers, true),
            new Setting("m_OneWayPlatforms", "OneWayPlatforms", " 0", p => p.OneWayPlatforms, false),
            new Setting("m_UpdateMode", "UpdateMode", " 1", p => p.UpdateMode, PredictionUpdateMode.Manual),
            new Setting("m_ImminentLeadTime", "ImminentLeadTime", " 0.3", p => p.ImminentLeadTime, 0.3f),
        };

        // What 0.1.0 wrote for a predictor left at its defaults (its field initializers), in its layout.
        const string k_DefaultsAt010 = "  m_MotionModel: 0\n  m_TimeStep: 0.02\n  m_MaxSteps: 500\n  m_MaxTime: 10\n  m_TerminalSpeed: 0\n"
            + "  m_RiseGravityMultiplier: 1\n  m_FallGravityMultiplier: 1\n  m_GroundLayers:\n    serializedVersion: 2\n    m_Bits: 4294967291\n"
            + "  m_CastShape: 4\n  m_ProbeOffset: {x: 0, y: 0}\n  m_ProbeRadius: 0.5\n  m_ProbeSize: {x: 1, y: 2}\n  m_CapsuleDirection: 0\n"
            + "  m_MaxGroundAngle: 45\n  m_IncludeTriggers: 0\n  m_OneWayPlatforms: 1\n  m_UpdateMode: 0\n  m_ImminentLeadTime: 0.15\n";

        [SetUp]
        public void CreateFolder()
        {
            m_Root = Path.Combine(Path.GetTempPath(), "touchdown-migration-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Root);
            File.Copy(Path.Combine(DemoRun.PackageRoot, "Runtime", "Unity", "LandingPredictor.cs.meta"), Path.Combine(m_Root, "LandingPredictor.cs.meta"));
            File.WriteAllText(Path.Combine(m_Root, nameof(CallbackProbe) + ".cs.meta"), "fileFormatVersion: 2\nguid: " + k_ProbeGuid + "\n");
        }

        [TearDown]
        public void DeleteFolder() => Directory.Delete(m_Root, true);

        static string OldLayout() => string.Concat(k_Saved.Select(s => "  " + s.Key + ":" + string.Format(s.Yaml, "  ") + "\n"));

        static string SettingsLayout() =>
            "  m_Settings:\n" + string.Concat(k_Saved.Select(s => "    " + s.SettingsKey + ":" + string.Format(s.Yaml, "    ") + "\n"));

        // One GameObject with its Transform and a LandingPredictor holding `fields`, loaded; the predictor.
        LandingPredictor Load(string fields)
        {
            string guid = File.ReadLines(Path.Combine(m_Root, "LandingPredictor.cs.meta")).First(l => l.StartsWith("guid: ", StringComparison.Ordinal)).Substring(6);
            return Load<LandingPredictor>(guid, fields);
        }

        T Load<T>(string guid, string fields) where T : MonoBehaviour
        {
            string path = Path.Combine(m_Root, "Migration.unity");
            File.WriteAllText(path, "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n"
                + "--- !u!1 &10\nGameObject:\n  m_Component:\n  - component: {fileID: 11}\n  - component: {fileID: 12}\n  m_Layer: 0\n  m_Name: Body\n  m_IsActive: 1\n"
                + "--- !u!4 &11\nTransform:\n  m_GameObject: {fileID: 10}\n  m_LocalRotation: {x: 0, y: 0, z: 0, w: 1}\n  m_LocalPosition: {x: 0, y: 0, z: 0}\n"
                + "  m_LocalScale: {x: 1, y: 1, z: 1}\n  m_Children: []\n  m_Father: {fileID: 0}\n"
                + "--- !u!114 &12\nMonoBehaviour:\n  m_GameObject: {fileID: 10}\n  m_Enabled: 1\n  m_Script: {fileID: 11500000, guid: " + guid + ", type: 3}\n"
                + "  m_Name: \n  m_EditorClassIdentifier: \n" + fields);
            return SceneLoader.Load(path, m_Root, typeof(T).Assembly)[0].GetComponent<T>();
        }

        static void AssertSaved(LandingPredictor predictor)
        {
            foreach (Setting s in k_Saved)
                Assert.That(s.Read(predictor), Is.EqualTo(s.Expected), s.Key);
        }

        static object[] Properties(LandingPredictor predictor) => k_Saved.Select(s => s.Read(predictor)).ToArray();

        // The properties of a predictor that never went through deserialization: the defaults of a new component.
        static object[] NewComponentProperties() => Properties(new GameObject("New").AddComponent<LandingPredictor>());

        [Test]
        public void Saved_TheTableHoldsNoDefault_SoEveryRowCanFail()
        {
            object[] defaults = NewComponentProperties();
            for (int i = 0; i < k_Saved.Length; i++)
                Assert.That(k_Saved[i].Expected, Is.Not.EqualTo(defaults[i]), k_Saved[i].Key);
        }

        [Test]
        public void Load_SavedWith010_KeepsEverySetting() => AssertSaved(Load(OldLayout()));

        [Test]
        public void Load_SavedWith010_OutOfRangeValuesClampedAsAnInspectorEditIs()
        {
            LandingPredictor predictor = Load(OldLayout().Replace("m_MaxGroundAngle: 30", "m_MaxGroundAngle: 500")
                .Replace("m_MaxSteps: 250", "m_MaxSteps: 0").Replace("m_TimeStep: 0.01", "m_TimeStep: NaN"));

            Assert.That(predictor.MaxGroundAngle, Is.EqualTo(PredictionLimits.MaxGroundAngle), "above the range: its top");
            Assert.That(predictor.MaxSteps, Is.EqualTo(PredictionLimits.MinSteps), "below the range: its bottom");
            Assert.That(predictor.TimeStep, Is.EqualTo(NewComponentProperties()[1]), "NaN: the default");
            Assert.That(predictor.MaxTime, Is.EqualTo(4f), "the other values still migrate");
        }

        [Test]
        public void Load_CurrentLayout_LegacyValuesDoNotOverrideIt() =>
            AssertSaved(Load(SettingsLayout() + "  m_SerializedVersion: 1\n" + k_DefaultsAt010));

        [Test]
        public void Load_SettingsWithoutVersion_Unchanged() => AssertSaved(Load(SettingsLayout()));

        [Test]
        public void Load_NeitherLayout_GetsTheDefaults() => Assert.That(Properties(Load("")), Is.EqualTo(NewComponentProperties()));

        [Test]
        public void Load_DefaultsSavedWith010_GetsTheDefaults() => Assert.That(Properties(Load(k_DefaultsAt010)), Is.EqualTo(NewComponentProperties()));

        [Test]
        public void Load_CallbackReceiver_OnAfterDeserializeOnceAfterItsFieldsBeforeAwake()
        {
            CallbackProbe probe = Load<CallbackProbe>(k_ProbeGuid, "  m_Speed: 2.5\n");

            Assert.That(probe.Callbacks, Is.EqualTo(1));
            Assert.That(probe.SpeedAtCallback, Is.EqualTo(2.5f), "the file's value was in the field");
            Assert.That(probe.AwokeBeforeCallback, Is.False);
        }

        /// <summary>
        /// Saving after the migration (OnBeforeSerialize) writes the current version and the legacy fields at their "absent"
        /// values, and loading that state again (OnAfterDeserialize) keeps the migrated settings: the migration runs once.
        /// </summary>
        [Test]
        public void Reserialize_AfterMigration_WritesVersionOneAndMigratesOnce()
        {
            LandingPredictor predictor = Load(OldLayout());
            var receiver = (ISerializationCallbackReceiver)predictor;

            receiver.OnBeforeSerialize();
            Assert.That(SceneLoader.SerializedField(typeof(LandingPredictor), "m_SerializedVersion").GetValue(predictor), Is.EqualTo(1));
            Assert.That((float)SceneLoader.SerializedField(typeof(LandingPredictor), "m_TimeStep").GetValue(predictor), Is.EqualTo(float.NegativeInfinity));
            Assert.That((int)SceneLoader.SerializedField(typeof(LandingPredictor), "m_MaxSteps").GetValue(predictor), Is.Negative);
            receiver.OnAfterDeserialize();
            AssertSaved(predictor);
        }
    }
}
