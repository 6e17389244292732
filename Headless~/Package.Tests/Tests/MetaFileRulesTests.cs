using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace Touchdown.PackageTests
{
    public class MetaFileRulesTests
    {
        static IEnumerable<TestCaseData> BrokenMetas()
        {
            yield return Broken.Case("Check_FileMetaMissing_ReportsMissing", t => t.Delete("Runtime/Core/Solver.cs.meta"), "missing Runtime/Core/Solver.cs.meta");
            yield return Broken.Case("Check_FolderMetaMissing_ReportsMissing", t => t.Delete("Runtime/Core.meta"), "missing Runtime/Core.meta");
            yield return Broken.Case("Check_TopLevelMetaMissing_ReportsMissing", t => t.Delete("LICENSE.meta"), "missing LICENSE.meta");
            yield return Broken.Case("Check_SampleFileMetaMissing_ReportsMissing", t => t.Delete("Samples~/Demo/README.md.meta"), "missing Samples~/Demo/README.md.meta");
            yield return Broken.Case("Check_NewTopLevelFolder_ReportsMissing", t => t.Write("Extras/notes.txt", "x"), "missing Extras.meta");
            yield return Broken.Case("Check_NewFileDeepInTests_ReportsMissing", t => t.Write("Tests/Core/Deep/X.cs", "class X { }").Meta("Tests/Core/Deep"), "missing Tests/Core/Deep/X.cs.meta");
            yield return Broken.Case("Check_AssetDeleted_ReportsOrphan", t => t.Delete("Runtime/Core/Solver.cs"), "Runtime/Core/Solver.cs.meta: orphan meta");
            yield return Broken.Case("Check_TopLevelOrphan_ReportsOrphan", t => t.Delete("README.md"), "README.md.meta: orphan meta");
            yield return Broken.Case("Check_SampleOrphan_ReportsOrphan", t => t.Write("Samples~/Demo/Old.cs.meta", "fileFormatVersion: 2\nguid: 00000000000000000000000000000001\n"), "Samples~/Demo/Old.cs.meta: orphan meta");
            yield return Broken.Case("Check_FolderDeletedMetaKept_ReportsOrphan", t => t.Delete("Editor"), "Editor.meta: orphan meta");
            yield return Broken.Case("Check_MetaForHiddenFolder_ReportsNotImported", t => t.Meta("Headless~"), "Headless~.meta: meta for Headless~, which Unity does not import");
            yield return Broken.Case("Check_MetaForDotFile_ReportsNotImported", t => t.Write("Runtime/.keep", "").Meta("Runtime/.keep"), "which Unity does not import");
            yield return Broken.Case("Check_DuplicateGuid_ReportsDuplicate", t => t.WriteMeta("README.md", Guid(t, "LICENSE")), "is also used by LICENSE.meta");
            yield return Broken.Case("Check_UppercaseGuid_ReportsGuid", t => t.WriteMeta("README.md", "0123456789ABCDEF0123456789ABCDEF"), "needs exactly one \"guid");
            yield return Broken.Case("Check_ShortGuid_ReportsGuid", t => t.WriteMeta("README.md", "0123456789abcdef0123456789abcde"), "needs exactly one \"guid");
            yield return Broken.Case("Check_NoFileFormatVersion_ReportsFormat", t => t.Replace("README.md.meta", "fileFormatVersion: 2\n", ""), "fileFormatVersion: 2");
            yield return Broken.Case("Check_FolderMetaWithoutFolderAsset_ReportsFolderAsset", t => t.Replace("Runtime.meta", "folderAsset: yes\n", ""), "folderAsset must be \"yes\"");
            yield return Broken.Case("Check_FileMetaWithFolderAsset_ReportsFolderAsset", t => t.Replace("LICENSE.meta", "fileFormatVersion: 2\n", "fileFormatVersion: 2\nfolderAsset: yes\n"), "folderAsset must be absent");
        }

        static string Guid(FixtureTree t, string asset)
        {
            foreach (string line in t.Read(asset + ".meta").Split('\n'))
            {
                if (line.StartsWith("guid: ", StringComparison.Ordinal))
                    return line.Substring(6);
            }
            throw new ArgumentException(asset + ".meta has no guid");
        }

        [Test]
        public void Check_GoodPackage_ReportsNothing()
        {
            Assert.That(Broken.Problems(t => { }, MetaFileRules.Check), Is.Empty);
        }

        [Test]
        public void Check_HiddenFilesWithoutMetas_ReportsNothing()
        {
            List<string> problems = Broken.Problems(t => t.Write("Runtime/.DS_Store", "").Write("Runtime/Core/Notes~/a.txt", "").Write("Documentation~/b.md", ""), MetaFileRules.Check);
            Assert.That(problems, Is.Empty);
        }

        [Test]
        public void Check_SampleFolderWithOptionalMeta_ReportsNothing()
        {
            Assert.That(Broken.Problems(t => t.Meta("Samples~/Demo"), MetaFileRules.Check), Is.Empty);
        }

        [Test]
        public void Check_GitIgnoredPictureWithoutMeta_ReportsNothing()
        {
            using (FixtureTree t = GoodPackage.Create())
            {
                t.Write(".gitignore", "/*.svg\n/*.png\n").Write("landing.svg", "<svg/>").Write("Runtime/Core/bin/x.dll", "");
                t.Write("Runtime/.gitignore", "bin/\n");
                Git(t.Root, "init", "--quiet");

                Assert.That(MetaFileRules.Check(t.Root), Is.Empty);
                Assert.That(MetaFileRules.ImportedAssets(t.Root), Has.No.Member("landing.svg").And.No.Member("Runtime/Core/bin"));
            }
        }

        [Test]
        public void Check_UntrackedPictureNotIgnored_ReportsMissing()
        {
            using (FixtureTree t = GoodPackage.Create())
            {
                t.Write("landing.svg", "<svg/>");
                Git(t.Root, "init", "--quiet");

                Assert.That(MetaFileRules.Check(t.Root), Has.Some.Contains("missing landing.svg.meta"));
            }
        }

        static void Git(string root, params string[] args)
        {
            var start = new System.Diagnostics.ProcessStartInfo("git") { WorkingDirectory = root, UseShellExecute = false };
            foreach (string arg in args)
                start.ArgumentList.Add(arg);
            using (var git = System.Diagnostics.Process.Start(start))
            {
                git.WaitForExit();
                Assert.That(git.ExitCode, Is.EqualTo(0), "git " + string.Join(" ", args));
            }
        }

        [Test]
        public void ImportedAssets_GoodPackage_ListsExactlyTheVisibleEntries()
        {
            var expected = new List<string>
            {
                "CHANGELOG.md", "Editor", "Editor/Touchdown.Editor.asmdef", "LICENSE", "README.md",
                "Runtime", "Runtime/Core", "Runtime/Core/Solver.cs", "Runtime/Core/Touchdown.Core.asmdef",
                "Runtime/Unity", "Runtime/Unity/Predictor.cs", "Runtime/Unity/Touchdown.asmdef",
                "Samples~/Demo/Demo.cs", "Samples~/Demo/README.md", "Samples~/Demo/Touchdown.Samples.Demo.asmdef",
                "Tests", "Tests/Core", "Tests/Core/Touchdown.Core.Tests.asmdef", "package.json",
            };
            expected.Sort(StringComparer.Ordinal);
            using (FixtureTree t = GoodPackage.Create())
            {
                Assert.That(MetaFileRules.ImportedAssets(t.Root), Is.EqualTo(expected));
            }
        }

        [TestCaseSource(nameof(BrokenMetas))]
        public void Check_BrokenMeta_ReportsProblem(Action<FixtureTree> breakIt, string expected)
        {
            Assert.That(Broken.Problems(breakIt, MetaFileRules.Check), Has.Some.Contains(expected));
        }
    }
}
