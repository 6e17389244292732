using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace Touchdown.PackageTests
{
    public class AssemblyDefinitionRulesTests
    {
        const string k_Core = "Runtime/Core/Touchdown.Core.asmdef";
        const string k_Unity = "Runtime/Unity/Touchdown.asmdef";
        const string k_Editor = "Editor/Touchdown.Editor.asmdef";
        const string k_Tests = "Tests/Core/Touchdown.Core.Tests.asmdef";

        static IEnumerable<TestCaseData> BrokenAssemblies()
        {
            yield return Broken.Case("Check_InvalidJson_ReportsInvalidJson", t => t.Replace(k_Unity, "\"name\"", "name"), "invalid JSON");
            yield return Broken.Case("Check_RootArray_ReportsObject", t => t.Write(k_Unity, "[]"), "the root must be an object");
            yield return Broken.Case("Check_NameMissing_ReportsName", t => t.Replace(k_Editor, "\"name\": \"Touchdown.Editor\"", "\"title\": \"Touchdown.Editor\""), "name is missing");
            yield return Broken.Case("Check_DuplicateName_ReportsDuplicate", t => t.Replace(k_Editor, "\"name\": \"Touchdown.Editor\"", "\"name\": \"Touchdown\""), "name Touchdown is also used by");
            yield return Broken.Case("Check_RootNamespaceEmpty_ReportsRootNamespace", t => t.Replace(k_Unity, "\"rootNamespace\": \"Touchdown\"", "\"rootNamespace\": \"\""), "rootNamespace is missing");
            yield return Broken.Case("Check_GuidReference_ReportsGuid", t => t.Replace(k_Unity, "[\"Touchdown.Core\"]", "[\"GUID:0123456789abcdef0123456789abcdef\"]"), "uses a GUID");
            yield return Broken.Case("Check_UnknownReference_ReportsUnknown", t => t.Replace(k_Unity, "[\"Touchdown.Core\"]", "[\"Touchdown.Kore\"]"), "reference Touchdown.Kore is neither");
            yield return Broken.Case("Check_ReferencesNotArray_ReportsArray", t => t.Replace(k_Unity, "[\"Touchdown.Core\"]", "\"Touchdown.Core\""), "\"references\" must be an array");
            yield return Broken.Case("Check_IncludeAndExcludePlatforms_ReportsBoth", t => t.Replace(k_Unity, "\"noEngineReferences\": false", "\"includePlatforms\": [\"Editor\"], \"excludePlatforms\": [\"Android\"]"), "both includePlatforms and excludePlatforms");
            yield return Broken.Case("Check_EditorAssemblyForAllPlatforms_ReportsEditorOnly", t => t.Replace(k_Editor, "\"includePlatforms\": [\"Editor\"]", "\"includePlatforms\": []"), "an Editor assembly needs includePlatforms");
            yield return Broken.Case("Check_TestAssemblyWithoutDefine_ReportsDefine", t => t.Replace(k_Tests, "[\"UNITY_INCLUDE_TESTS\"]", "[]"), "defineConstraints");
            yield return Broken.Case("Check_TestAssemblyWithoutNUnit_ReportsPrecompiled", t => t.Replace(k_Tests, "[\"nunit.framework.dll\"]", "[]"), "precompiledReferences");
            yield return Broken.Case("Check_TestAssemblyAutoReferencedOmitted_ReportsAutoReferenced", t => t.Replace(k_Tests, "\"autoReferenced\": false, ", ""), "autoReferenced false");
            yield return Broken.Case("Check_CoreWithEngineReferences_ReportsNoEngineReferences", t => t.Replace(k_Core, "\"noEngineReferences\": true", "\"noEngineReferences\": false"), "needs noEngineReferences true");
            yield return Broken.Case("Check_CoreWithoutNoEngineReferences_ReportsNoEngineReferences", t => t.Replace(k_Core, "\"noEngineReferences\": true", "\"autoReferenced\": true"), "needs noEngineReferences true");
            yield return Broken.Case("Check_CoreAsmdefMissing_ReportsNoCore", t => t.Delete(k_Core).Delete(k_Core + ".meta").Replace(k_Unity, "[\"Touchdown.Core\"]", "[]").Replace(k_Tests, "\"Touchdown.Core\", ", ""), "no asmdef named Touchdown.Core");
            yield return Broken.Case("Check_CoreAsmdefInSubfolder_ReportsLocation", t => t.Write("Runtime/Core/Sub/Touchdown.Core.asmdef", t.Read(k_Core)).Delete(k_Core), "must sit directly in Runtime/Core");
            yield return Broken.Case("Check_SampleCodeWithoutAsmdef_ReportsSampleAsmdef", t => t.Delete("Samples~/Demo/Touchdown.Samples.Demo.asmdef"), "sample code needs its own asmdef");
        }

        [Test]
        public void Check_GoodPackage_ReportsNothing()
        {
            Assert.That(Broken.Problems(t => { }, AssemblyDefinitionRules.Check), Is.Empty);
        }

        [Test]
        public void Check_ReferenceToSampleAssembly_IsKnown()
        {
            // Any asmdef in the scanned folders counts as existing, Samples~ included.
            List<string> problems = Broken.Problems(t => t.Replace(k_Editor, "[\"Touchdown\"]", "[\"Touchdown\", \"Touchdown.Samples.Demo\"]"), AssemblyDefinitionRules.Check);
            Assert.That(problems, Is.Empty);
        }

        [Test]
        public void Check_SampleTestAssemblyWithoutDefine_ReportsDefine()
        {
            const string asmdef = "{ \"name\": \"Touchdown.Samples.Demo.Tests\", \"rootNamespace\": \"Demo.Tests\", \"references\": [], "
                + "\"overrideReferences\": true, \"precompiledReferences\": [\"nunit.framework.dll\"], \"autoReferenced\": false, \"defineConstraints\": [] }";
            List<string> problems = Broken.Problems(t => t.Write("Samples~/Demo/Tests/Touchdown.Samples.Demo.Tests.asmdef", asmdef), AssemblyDefinitionRules.Check);
            Assert.That(problems, Has.Some.Contains("Samples~/Demo/Tests/Touchdown.Samples.Demo.Tests.asmdef: a test assembly needs defineConstraints"));
        }

        [TestCaseSource(nameof(BrokenAssemblies))]
        public void Check_BrokenAssembly_ReportsProblem(Action<FixtureTree> breakIt, string expected)
        {
            Assert.That(Broken.Problems(breakIt, AssemblyDefinitionRules.Check), Has.Some.Contains(expected));
        }
    }
}
