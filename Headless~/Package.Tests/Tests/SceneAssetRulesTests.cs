using System.Collections.Generic;
using NUnit.Framework;

namespace Touchdown.PackageTests
{
    /// <summary>The sample scene checks on small fixture packages (one script, one scene), then on this package.</summary>
    public class SceneAssetRulesTests
    {
        const string k_ScriptGuid = "11111111111111111111111111111111";

        const string k_Script = @"using UnityEngine;
namespace Fixture
{
    [System.Serializable]
    public sealed class Chain
    {
        [SerializeField] Transform m_Hip;
    }

    public sealed class Mover : MonoBehaviour
    {
        [SerializeField] float m_Speed = 1f;
        [SerializeField] Transform m_Target;
        [SerializeField] Chain m_Chain = new Chain();
        public float Speed => m_Speed;
        void Move(float m_Other) { }
    }
}
";

        static string Scene(string moverFields, string transformFather = "{fileID: 0}", string extra = "") =>
            "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n"
            + "--- !u!1 &10\nGameObject:\n  m_Component:\n  - component: {fileID: 11}\n  - component: {fileID: 12}\n  m_Name: Mover\n"
            + "--- !u!4 &11\nTransform:\n  m_GameObject: {fileID: 10}\n  m_Children:\n  - {fileID: 21}\n  m_Father: " + transformFather + "\n"
            + "--- !u!114 &12\nMonoBehaviour:\n  m_GameObject: {fileID: 10}\n  m_Enabled: 1\n  m_Script: {fileID: 11500000, guid: " + k_ScriptGuid
            + ", type: 3}\n  m_Name: \n" + moverFields
            + "--- !u!1 &20\nGameObject:\n  m_Component:\n  - component: {fileID: 21}\n  m_Name: Child\n"
            + "--- !u!4 &21\nTransform:\n  m_GameObject: {fileID: 20}\n  m_Children: []\n  m_Father: {fileID: 11}\n" + extra;

        const string k_GoodFields = "  m_Speed: 2\n  m_Target: {fileID: 21}\n  m_Chain:\n    m_Hip: {fileID: 21}\n";

        static List<string> Problems(string scene)
        {
            using (var tree = new FixtureTree())
            {
                tree.Write("Samples~/S/Mover.cs", k_Script).WriteMeta("Samples~/S/Mover.cs", k_ScriptGuid)
                    .Write("Samples~/S/Scene.unity", scene).Meta("Samples~/S/Scene.unity");
                return SceneAssetRules.Check(tree.Root);
            }
        }

        [Test]
        public void Check_GoodScene_NoProblem()
        {
            Assert.That(Problems(Scene(k_GoodFields)), Is.Empty);
        }

        static IEnumerable<TestCaseData> BadScenes()
        {
            yield return new TestCaseData(Scene(k_GoodFields.Replace("m_Speed", "m_Sped")), "m_Sped is not a field of Mover")
                .SetName("Check_MisspeltKey_Reported");
            yield return new TestCaseData(Scene(k_GoodFields + "  Speed: 3\n"), "Speed is not a field of Mover")
                .SetName("Check_PropertyNameAsKey_Reported");
            yield return new TestCaseData(Scene(k_GoodFields + "  m_Other: 3\n"), "m_Other is not a field of Mover")
                .SetName("Check_ParameterNameAsKey_Reported");
            yield return new TestCaseData(Scene(k_GoodFields.Replace("m_Hip", "m_Knee")), "Mover.m_Chain.m_Knee is not a field declared")
                .SetName("Check_MisspeltNestedKey_Reported");
            yield return new TestCaseData(Scene(k_GoodFields.Replace("{fileID: 21}\n  m_Chain", "{fileID: 99}\n  m_Chain")), "fileID 99 names no document")
                .SetName("Check_DanglingReference_Reported");
            yield return new TestCaseData(Scene(k_GoodFields + "  m_Target: {fileID: 400000, guid: 22222222222222222222222222222222, type: 2}\n"),
                "guid 22222222222222222222222222222222 is in no .meta").SetName("Check_UnknownAssetGuid_Reported");
            yield return new TestCaseData(Scene(k_GoodFields.Replace("m_Speed: 2\n", "m_Speed: 2\n"), extra: "--- !u!4 &21\nTransform:\n  m_GameObject: {fileID: 20}\n"),
                "fileID 21 is also used").SetName("Check_DuplicateFileId_Reported");
            yield return new TestCaseData(Scene(k_GoodFields, transformFather: "{fileID: 21}"), "does not list it in m_Children")
                .SetName("Check_FatherNotListingChild_Reported");
            yield return new TestCaseData(Scene(k_GoodFields).Replace("guid: " + k_ScriptGuid, "guid: 33333333333333333333333333333333"),
                "is not a script's .meta").SetName("Check_UnknownScriptGuid_Reported");
            yield return new TestCaseData(Scene(k_GoodFields).Replace("--- !u!114 &12\nMonoBehaviour:\n  m_GameObject: {fileID: 10}", "--- !u!114 &12\nMonoBehaviour:\n  m_GameObject: {fileID: 20}"),
                "names another in m_GameObject").SetName("Check_ComponentOfAnotherGameObject_Reported");
            yield return new TestCaseData(Scene(k_GoodFields).Replace("%TAG !u! tag:unity3d.com,2011:\n", ""), "does not start with Unity's")
                .SetName("Check_NotUnityYaml_Reported");
        }

        [TestCaseSource(nameof(BadScenes))]
        public void Check_BadScene_ReportsTheFault(string scene, string expected)
        {
            List<string> problems = Problems(scene);

            Assert.That(problems, Has.Some.Contains(expected), string.Join("\n", problems));
        }

        [Test]
        public void Check_ThisPackage_SampleScenesResolve()
        {
            string root = PackageRoot.Find();
            Assert.That(SceneAssetRules.Files(root), Does.Contain("Samples~/LandingLegs/LandingLegs.unity"), "the scan finds the sample scene");
            Assert.That(SceneAssetRules.Check(root), Is.Empty);
        }
    }
}
