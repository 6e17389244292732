using System;
using System.IO;
using NUnit.Framework;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// Every C# file follows the layout of the root .editorconfig, checked by the formatter itself
    /// (<c>Headless~/Tools/format.sh --verify-no-changes</c>); running <c>bash Headless~/Tools/format.sh</c> fixes what fails.
    /// </summary>
    public class FormattingTests
    {
        static readonly TimeSpan s_Timeout = TimeSpan.FromMinutes(5);

        [Test]
        public void CSharpFiles_ThisPackage_FollowTheEditorConfigLayout()
        {
            FormattingCheck.Result result = FormattingCheck.Run(PackageRoot.Find(), s_Timeout);
            Assert.That(result.Files, Is.Empty, "run `bash Headless~/Tools/format.sh` to fix:\n  " + string.Join("\n  ", result.Files));
            Assert.That(result.ExitCode, Is.EqualTo(0), result.Output);
        }

        [Test]
        public void EditorConfig_ThisPackage_IsAtTheRootAndNotAUnityAsset()
        {
            // Unity imports no file whose name starts with '.', so the style file needs (and must have) no .meta.
            string root = PackageRoot.Find();
            Assert.That(File.Exists(Path.Combine(root, ".editorconfig")), Is.True);
            Assert.That(MetaFileRules.ImportedAssets(root), Has.No.Member(".editorconfig"));
            Assert.That(File.Exists(Path.Combine(root, ".editorconfig.meta")), Is.False);
        }

        [Test]
        public void Check_MisformattedFileAndBuildOutput_ReportsOnlyTheSourceFile()
        {
            // A tree with the real .editorconfig and script: a badly laid out source is reported by path, and the same text
            // under bin/ and obj/ is not looked at.
            string root = PackageRoot.Find();
            const string bad = "namespace A\n{\n  class B{void F(){int a=1;}}\n}\n";
            using (var t = new FixtureTree())
            {
                t.Write(".editorconfig", File.ReadAllText(Path.Combine(root, ".editorconfig")));
                t.Write("Headless~/Tools/format.sh", File.ReadAllText(Path.Combine(root, "Headless~", "Tools", "format.sh")));
                t.Write("Runtime/Good.cs", "namespace A\n{\n    class C\n    {\n    }\n}\n");
                t.Write("Tests/Bad.cs", bad);
                t.Write("Headless~/Core/obj/Generated.cs", bad);
                t.Write("Headless~/Core/bin/Generated.cs", bad);

                FormattingCheck.Result result = FormattingCheck.Run(t.Root, s_Timeout);

                Assert.That(result.Files, Is.EqualTo(new[] { "Tests/Bad.cs" }), result.Output);
                Assert.That(result.ExitCode, Is.Not.EqualTo(0));
                Assert.That(t.Read("Tests/Bad.cs"), Is.EqualTo(bad), "verifying changes nothing");
            }
        }
    }
}
