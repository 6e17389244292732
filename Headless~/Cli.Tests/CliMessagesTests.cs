using System.IO;
using System.Text;
using System.Text.Json;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>What a new user meets first: the command list, --version, typos, odd --out values, folders and standard input.</summary>
    public sealed class CliMessagesTests
    {
        [Test]
        public void Cli_NoArguments_ListsEveryCommandExitZero()
        {
            CliRun run = CliRun.Of();

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            foreach (string command in new[] { "predict", "draw", "legs" })
                Assert.That(run.Stdout, Does.Match("(?m)^  " + command + " "), command);
        }

        [Test]
        public void Cli_Version_IsThePackageJsonVersion()
        {
            string version = JsonDocument.Parse(File.ReadAllText(PackageJson())).RootElement.GetProperty("version").GetString();

            CliRun run = CliRun.Of("--version");

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(run.Stdout.Trim(), Is.EqualTo(version));
        }

        [TestCase("drwa", "draw")]
        [TestCase("predcit", "predict")]
        [TestCase("leg", "legs")]
        public void Cli_MistypedCommand_OneLineWithSuggestion(string typed, string meant)
        {
            CliRun run = CliRun.Of(typed);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            ErrorLine.Names(run.ErrorLines[0], typed, "predict", "plan", "draw", "legs", meant + "?");
        }

        [Test]
        public void Cli_UnrelatedCommand_NoSuggestion()
        {
            CliRun run = CliRun.Of("fly");

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, "fly", "predict", "plan", "draw", "legs");
            Assert.That(run.Stderr, Does.Not.Contain("?"), "nothing close enough to suggest");
        }

        [Test]
        public void Predict_MistypedOption_OneLineWithSuggestion()
        {
            CliRun run = CliRun.Of("predict", "--modle", "analytic");

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            ErrorLine.Names(run.ErrorLines[0], "--modle", "--model?");
        }

        [Test]
        public void Predict_FolderAsScenarioFile_SaysFolder()
        {
            string folder = TempFiles.NewPath("");
            Directory.CreateDirectory(folder);

            CliRun run = CliRun.Of("predict", folder);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, folder, "folder");
        }

        [TestCase("draw")]
        [TestCase("legs")]
        public void Draw_OutIsAFolder_OneLineNoFileWritten(string command)
        {
            string folder = TempFiles.NewPath("");
            Directory.CreateDirectory(folder);

            CliRun run = CliRun.Of(command, "--out", folder);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, "--out " + folder, "folder", ".svg", ".png");
            Assert.That(Directory.GetFileSystemEntries(folder), Is.Empty);
        }

        [Test]
        public void Draw_OutIsEmpty_OneLineWithoutDotNetWording()
        {
            CliRun run = CliRun.Of("draw", "--out", "");

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            ErrorLine.Names(run.ErrorLines[0], "--out", "empty");
            Assert.That(run.Stderr, Does.Not.Contain("Parameter"));
        }

        [TestCase(".jpg", "\".jpg\"")]
        [TestCase(".svg.txt", "\".txt\"")]
        [TestCase("", "no extension")]
        public void Draw_OutWithOtherExtension_RejectedNothingWritten(string extension, string problem)
        {
            string output = TempFiles.NewPath(extension);

            CliRun run = CliRun.Of("draw", "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, "--out " + output, problem, ".svg", ".png");
            Assert.That(File.Exists(output), Is.False);
        }

        [TestCase("predict")]
        [TestCase("draw")]
        [TestCase("legs")]
        public void Command_DashReadsStandardInput_SameOutputAsTheFile(string command)
        {
            string file = TempFiles.Example("flat-ground.json");

            CliRun fromFile = CliRun.Of(command, file);
            CliRun fromStdin = CliRun.WithInput(File.ReadAllBytes(file), command, "-");

            Assert.That(fromStdin.ExitCode, Is.EqualTo(0), fromStdin.Stderr);
            Assert.That(fromStdin.Stdout.Replace("(standard input)", file), Is.EqualTo(fromFile.Stdout));
        }

        [Test]
        public void Predict_BadStandardInput_NamedStandardInput()
        {
            CliRun run = CliRun.WithInput(Encoding.UTF8.GetBytes("{}"), "predict", "-");

            Assert.That(run.ExitCode, Is.EqualTo(2));
            ErrorLine.Only(run.ErrorLines, "(standard input)", "scenarios", "missing");
        }

        [Test]
        public void Legs_MoreScenariosThanAFigureShows_OneLineBeforeAnyWork()
        {
            string scenario = JsonDocument.Parse(ScenarioJson.Valid).RootElement.GetProperty("scenarios")[0].GetRawText();
            var many = new StringBuilder("{\"scenarios\": [");
            for (int i = 0; i <= FigureWriter.MaxPanels; i++) many.Append(i == 0 ? "" : ",").Append(scenario);
            string file = TempFiles.Write(many.Append("]}").ToString());
            string output = TempFiles.NewPath(".svg");

            CliRun run = CliRun.Of("legs", file, "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1), run.Stderr);
            ErrorLine.Names(run.ErrorLines[0], file, (FigureWriter.MaxPanels + 1).ToString(), FigureWriter.MaxPanels.ToString());
            Assert.That(File.Exists(output), Is.False);
        }

        [Test]
        public void Draw_MoreScenariosThanADrawingHolds_CountsThemAndStillChecksTheRest()
        {
            string scenario = JsonDocument.Parse(ScenarioJson.Valid).RootElement.GetProperty("scenarios")[0].GetRawText();
            int count = FigureWriter.MaxPanels + 2;
            var many = new StringBuilder("{\"scenarios\": [");
            for (int i = 0; i < count - 1; i++) many.Append(i == 0 ? "" : ",").Append(scenario);
            many.Append(",").Append(scenario.Replace("\"base\"", "\"last\"").Replace("\"radius\": 1.5", "\"radius\": 0"));
            string file = TempFiles.Write(many.Append("]}").ToString());
            string output = TempFiles.NewPath(".svg");

            CliRun run = CliRun.Of("draw", file, "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(2), "the last scenario is bad");
            ErrorLine.Only(run.ErrorLines, file, "scenarios[" + (count - 1) + "].terrain[2].radius", "positive", "0", "\"last\"");
            ErrorLine.Names(run.Stdout.Trim(), output, FigureWriter.MaxPanels.ToString(), count.ToString());
            Assert.That(run.Stdout.Trim(), Does.Not.Contain("\n"), "one summary line");
        }

        static string PackageJson()
        {
            var dir = new DirectoryInfo(TestContext.CurrentContext.TestDirectory);
            while (dir != null && !File.Exists(Path.Combine(dir.FullName, "package.json"))) dir = dir.Parent;
            Assert.That(dir, Is.Not.Null, "package.json above the test folder");
            return Path.Combine(dir.FullName, "package.json");
        }
    }
}
