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

        /// <summary>One recommended pattern everywhere: the three quick starts are one compile-checked file.</summary>
        [TestCase("README.md")]
        [TestCase("Documentation~/index.md")]
        [TestCase("Documentation~/landing-predictor.md")]
        public void QuickStart_IsTheCompileCheckedSnippet(string markdownPath)
        {
            Assert.That(FirstCSharpBlock(markdownPath), Is.EqualTo(Snippet("QuickStart.cs")));
        }

        [Test]
        public void JumpPlannerAiJump_IsTheCompileCheckedSnippet()
        {
            Assert.That(FirstCSharpBlock("Documentation~/jump-planner.md"), Is.EqualTo(Snippet("JumpPlannerAiJump.cs")));
        }
    }
}
