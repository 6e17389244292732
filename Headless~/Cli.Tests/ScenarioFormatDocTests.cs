using System.IO;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>The example output in Documentation~/scenario-format.md is what the CLI prints now.</summary>
    public sealed class ScenarioFormatDocTests
    {
        [Test]
        public void ScenarioFormat_ExampleOutput_IsCurrent()
        {
            string root = RepositoryRoot();
            string page = Path.Combine(root, "Documentation~", "scenario-format.md");
            string text = File.ReadAllText(page);

            string refreshed = CliOutputBlocks.Refresh(text, args => CliOutputBlocks.RunFrom(root, args));

            Assert.That(text, Does.Contain("<!-- cli-output: "), "the page has a generated example");
            Assert.That(refreshed, Is.EqualTo(text), "stale example output in " + page + ": regenerate it");
        }

        [Test]
        public void Refresh_StaleBlock_ReplacedByRunOutput()
        {
            string page = "before\n<!-- cli-output: predict a.json -->\n```json\nold\n```\n<!-- end cli-output -->\nafter\n";

            string refreshed = CliOutputBlocks.Refresh(page, args => string.Join("|", args));

            Assert.That(refreshed, Is.EqualTo("before\n<!-- cli-output: predict a.json -->\n```json\npredict|a.json\n```\n<!-- end cli-output -->\nafter\n"));
        }

        static string RepositoryRoot()
        {
            var dir = new DirectoryInfo(TestContext.CurrentContext.TestDirectory);
            while (dir != null && !File.Exists(Path.Combine(dir.FullName, "package.json"))) dir = dir.Parent;
            Assert.That(dir, Is.Not.Null, "package.json above the test folder");
            return dir.FullName;
        }
    }
}
