using System;
using System.IO;
using NUnit.Framework;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// The twin's scene loader on small hand-written scenes: objects exist and are deserialized before any Awake, the hierarchy and
    /// references resolve, inactive objects stay asleep, and a scene that does not match its scripts fails with the line named.
    /// </summary>
    public sealed class SceneLoaderTests
    {
        const string k_Guid = "0123456789abcdef0123456789abcdef";
        string m_Root;

        /// <summary>Stands for a user script: records what it saw in Awake.</summary>
        public sealed class SceneProbe : MonoBehaviour
        {
            [SerializeField] float m_Speed = 1f;
            [SerializeField] Transform m_Target;
            [SerializeField] Vector2[] m_Points;
            [SerializeField] Settings m_Settings = new Settings();
            public float SpeedAtAwake = float.NaN;
            public Transform TargetAtAwake;

            public Transform Target => m_Target;
            public Vector2[] Points => m_Points;
            public Settings Nested => m_Settings;

            void Awake()
            {
                SpeedAtAwake = m_Speed;
                TargetAtAwake = m_Target;
            }
        }

        /// <summary>A nested serializable class, as LegChain is.</summary>
        [Serializable]
        public sealed class Settings
        {
            public int Count = 3;
            public bool Flag;
        }

        [SetUp]
        public void CreateFolder()
        {
            m_Root = Path.Combine(Path.GetTempPath(), "touchdown-scene-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Root);
            File.WriteAllText(Path.Combine(m_Root, "SceneProbe.cs"), "");
            File.WriteAllText(Path.Combine(m_Root, "SceneProbe.cs.meta"), "fileFormatVersion: 2\nguid: " + k_Guid + "\n");
        }

        [TearDown]
        public void DeleteFolder() => Directory.Delete(m_Root, true);

        static string GameObject(long id, string name, bool active, params long[] components)
        {
            string list = "";
            foreach (long c in components)
                list += "  - component: {fileID: " + c + "}\n";
            return "--- !u!1 &" + id + "\nGameObject:\n  m_Component:\n" + list + "  m_Layer: 0\n  m_Name: " + name + "\n  m_IsActive: " + (active ? 1 : 0) + "\n";
        }

        static string Transform(long id, long gameObject, string position, long father, params long[] children)
        {
            string list = children.Length == 0 ? " []\n" : "\n";
            foreach (long c in children)
                list += "  - {fileID: " + c + "}\n";
            return "--- !u!4 &" + id + "\nTransform:\n  m_GameObject: {fileID: " + gameObject + "}\n  m_LocalRotation: {x: 0, y: 0, z: 0, w: 1}\n"
                + "  m_LocalPosition: " + position + "\n  m_LocalScale: {x: 1, y: 1, z: 1}\n  m_Children:" + list + "  m_Father: {fileID: " + father + "}\n";
        }

        static string Probe(long id, long gameObject, string fields) =>
            "--- !u!114 &" + id + "\nMonoBehaviour:\n  m_GameObject: {fileID: " + gameObject + "}\n  m_Enabled: 1\n  m_Script: {fileID: 11500000, guid: "
            + k_Guid + ", type: 3}\n  m_Name: \n" + fields;

        const string k_Fields = "  m_Speed: 2.5\n  m_Target: {fileID: 21}\n  m_Points:\n  - {x: 1, y: 2}\n  - {x: -3, y: 0.5}\n  m_Settings:\n    Count: 7\n    Flag: 1\n";

        string Write(string body)
        {
            string path = Path.Combine(m_Root, "Test.unity");
            File.WriteAllText(path, "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n" + body);
            return path;
        }

        string TwoObjects(bool childActive, string fields) => Write(
            GameObject(10, "Parent", true, 11, 12) + Transform(11, 10, "{x: 1, y: 2, z: 0}", 0, 21) + Probe(12, 10, fields)
            + GameObject(20, "Child", childActive, 21) + Transform(21, 20, "{x: 0.5, y: 0, z: 0}", 11));

        [Test]
        public void Load_ProbeScene_FieldsAndReferencesSetBeforeAwake()
        {
            SceneLoader.Load(TwoObjects(true, k_Fields), m_Root, typeof(SceneProbe).Assembly);

            SceneProbe probe = SceneGraph.Objects[0].GetComponent<SceneProbe>();
            Transform child = SceneGraph.Objects[1].transform;
            Assert.That(probe.SpeedAtAwake, Is.EqualTo(2.5f));
            Assert.That(probe.TargetAtAwake, Is.SameAs(child));
            Assert.That(probe.Points, Is.EqualTo(new[] { new Vector2(1f, 2f), new Vector2(-3f, 0.5f) }));
            Assert.That(probe.Nested.Count, Is.EqualTo(7));
            Assert.That(probe.Nested.Flag, Is.True);
            Assert.That(child.position.x, Is.EqualTo(1.5f), "the child's local position composes with its parent's");
            Assert.That(child.position.y, Is.EqualTo(2f));
        }

        [Test]
        public void Load_MissingKey_KeepsTheFieldInitializer()
        {
            SceneLoader.Load(TwoObjects(true, "  m_Target: {fileID: 0}\n"), m_Root, typeof(SceneProbe).Assembly);

            SceneProbe probe = SceneGraph.Objects[0].GetComponent<SceneProbe>();
            Assert.That(probe.SpeedAtAwake, Is.EqualTo(1f));
            Assert.That(probe.TargetAtAwake, Is.Null);
            Assert.That(probe.Nested.Count, Is.EqualTo(3));
        }

        [Test]
        public void Load_InactiveChild_StaysInactive()
        {
            SceneLoader.Load(TwoObjects(false, k_Fields), m_Root, typeof(SceneProbe).Assembly);

            Assert.That(SceneGraph.Objects[0].activeInHierarchy, Is.True);
            Assert.That(SceneGraph.Objects[1].activeSelf, Is.False);
        }

        [TestCase("  m_Sped: 2.5\n", "'m_Sped' is not a serialized field of SceneProbe", TestName = "Load_KeyNotAField_FailsNamingIt")]
        [TestCase("  m_Target: {fileID: 99}\n", "fileID 99 names nothing this file creates", TestName = "Load_DanglingReference_FailsNamingIt")]
        [TestCase("  m_Target: {fileID: 12}\n", "is a SceneProbe, not a Transform", TestName = "Load_ReferenceOfWrongType_FailsNamingIt")]
        public void Load_BadScene_ThrowsWithTheLine(string fields, string message)
        {
            var error = Assert.Throws<InvalidDataException>(() => SceneLoader.Load(TwoObjects(true, fields), m_Root, typeof(SceneProbe).Assembly));
            Assert.That(error.Message, Does.StartWith("Test.unity:").And.Contain(message));
        }

        [Test]
        public void Load_FatherNotListingTheChild_Fails()
        {
            string path = Write(GameObject(10, "Parent", true, 11) + Transform(11, 10, "{x: 0, y: 0, z: 0}", 0)
                + GameObject(20, "Child", true, 21) + Transform(21, 20, "{x: 0, y: 0, z: 0}", 11));

            var error = Assert.Throws<InvalidDataException>(() => SceneLoader.Load(path, m_Root, typeof(SceneProbe).Assembly));
            Assert.That(error.Message, Does.Contain("does not list this Transform"));
        }
    }
}
