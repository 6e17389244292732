using System.IO;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// The C# quick starts in the docs are the files the compile check builds (Headless~/UnityCheck/DocSnippets), so a
    /// snippet that stops compiling, or a doc edited without its checked copy, fails here.
    /// </summary>
    public class DocSnippetTests
    {
        static string Root => PackageRoot.Find();

        static string FirstCSharpBlock(string markdownPath)
        {
            Match match = Regex.Match(File.ReadAllText(Path.Combine(Root, markdownPath)), "```csharp\n(.*?)```", RegexOptions.Singleline);
            Assert.That(match.Success, Is.True, markdownPath + " has no ```csharp block");
            return match.Groups[1].Value.Replace("\r\n", "\n");
        }

        static string Snippet(string file) =>
            File.ReadAllText(Path.Combine(Root, "Headless~", "UnityCheck", "DocSnippets", file)).Replace("\r\n", "\n");

        [Test]
        public void ReadmeQuickStart_IsTheCompileCheckedSnippet()
        {
            Assert.That(FirstCSharpBlock("README.md"), Is.EqualTo(Snippet("ReadmeQuickStart.cs")));
        }

        [Test]
        public void IndexQuickStart_IsTheCompileCheckedSnippet()
        {
            // The checked copy renames the class so both quick starts can live in one assembly.
            Assert.That(FirstCSharpBlock("Documentation~/index.md").Replace("class LandingAnimator", "class IndexQuickStart"),
                Is.EqualTo(Snippet("IndexQuickStart.cs")));
        }

        [Test]
        public void JumpPlannerAiJump_IsTheCompileCheckedSnippet()
        {
            Assert.That(FirstCSharpBlock("Documentation~/jump-planner.md"), Is.EqualTo(Snippet("JumpPlannerAiJump.cs")));
        }

        [Test]
        public void LandingPredictorQuickStart_IsTheCompileCheckedSnippet()
        {
            Assert.That(FirstCSharpBlock("Documentation~/landing-predictor.md"), Is.EqualTo(Snippet("LandingPredictorQuickStart.cs")));
        }
    }
}
