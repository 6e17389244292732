using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Xml.Linq;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>The <c>draw</c> command's SVG, the demo scene, PNG output and help.</summary>
    public sealed class DrawTests
    {
        static readonly XNamespace s_Svg = "http://www.w3.org/2000/svg";

        [Test]
        public void Draw_NoArguments_DemoSvgOnStdout()
        {
            CliRun run = CliRun.Of("draw");

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            XDocument svg = XDocument.Parse(run.Stdout);
            Assert.That(svg.Root.Name, Is.EqualTo(s_Svg + "svg"));
            Assert.That(Panels(svg), Has.Length.EqualTo(1));
            Assert.That(run.Stdout, Does.Contain("demo: jump over uneven ground"));
        }

        [Test]
        public void Draw_Demo_EveryModelDrawnInItsColourWithLegend()
        {
            CliRun run = CliRun.Of("draw");

            XDocument svg = XDocument.Parse(run.Stdout);
            foreach (MotionModel model in Names.Models)
            {
                string color = ModelStyle.Color(model);
                int arcs = svg.Descendants(s_Svg + "polyline").Count(e => (string)e.Attribute("stroke") == color);
                Assert.That(arcs, Is.EqualTo(1), Names.Of(model) + ": one arc");
                bool legend = svg.Descendants(s_Svg + "text").Any(e => e.Value == Names.Of(model) && (string)e.Attribute("fill") == color);
                Assert.That(legend, Is.True, Names.Of(model) + " legend entry");
            }
        }

        [Test]
        public void Draw_ExampleFile_OnePanelPerScenarioLabelledWithPredictedTimes()
        {
            string file = TempFiles.Example("ceiling-and-wall.json");
            string output = TempFiles.NewPath(".svg");

            CliRun draw = CliRun.Of("draw", file, "--out", output);
            CliRun predict = CliRun.Of("predict", file, "--model", "fixed-step");

            Assert.That(draw.ExitCode, Is.EqualTo(0), draw.Stderr);
            Assert.That(draw.Stdout, Does.Contain(output + ": drew 2 scenarios"));
            XDocument svg = XDocument.Load(output);
            Assert.That(Panels(svg), Has.Length.EqualTo(2));
            string[] texts = svg.Descendants(s_Svg + "text").Select(e => e.Value).ToArray();
            foreach (string name in new[] { "ceiling-hit", "wall-hit" })
            {
                JsonElement r = predict.Result(name);
                string label = "fixed-step  t = " + r.GetProperty("time").GetDouble().ToString("F4", System.Globalization.CultureInfo.InvariantCulture)
                    + " s, step " + r.GetProperty("step").GetInt32();
                Assert.That(texts, Has.Member(label), "landing label of " + name);
                Assert.That(texts, Has.Member(name), "panel title");
            }
        }

        [Test]
        public void Draw_SeveralScenarios_GridOfTwoColumns()
        {
            CliRun run = CliRun.Of("draw", TempFiles.Example("flat-ground.json"));

            XDocument svg = XDocument.Parse(run.Stdout);
            XElement[] panels = Panels(svg);
            Assert.That(panels, Has.Length.EqualTo(4));
            string[] offsets = panels.Select(p => (string)p.Attribute("transform")).Distinct().ToArray();
            Assert.That(offsets, Has.Length.EqualTo(4), "panels do not overlap");
            // translate(x,y): two distinct x and two distinct y, so a 2 × 2 grid, and it fits the document.
            double[][] xy = offsets.Select(t => t.Substring(t.IndexOf('(') + 1).TrimEnd(')').Split(',')
                .Select(v => double.Parse(v, System.Globalization.CultureInfo.InvariantCulture)).ToArray()).ToArray();
            Assert.That(xy.Select(p => p[0]).Distinct().Count(), Is.EqualTo(2), "two columns");
            Assert.That(xy.Select(p => p[1]).Distinct().Count(), Is.EqualTo(2), "two rows");
            double width = double.Parse((string)svg.Root.Attribute("width"), System.Globalization.CultureInfo.InvariantCulture);
            Assert.That(xy.Max(p => p[0]), Is.LessThan(width), "every panel starts inside the picture");
        }

        [Test]
        public void Draw_PngOutput_PictureOfTheSvgWithoutAnExternalProgram()
        {
            string output = TempFiles.NewPath(".PNG");

            CliRun run = CliRun.Of("draw", "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(run.Stdout, Does.Contain(output + ": drew 1 scenario"));
            PngCheck.MatchesSvg(output, CliRun.Of("draw").Stdout);
        }

        [Test]
        public void Predict_NoArguments_DemoSceneLands()
        {
            CliRun run = CliRun.Of("predict");

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(run.Json.GetProperty("source").GetString(), Is.EqualTo("(built-in demo)"));
            JsonElement results = run.Json.GetProperty("results");
            Assert.That(results.GetArrayLength(), Is.EqualTo(1));
            Assert.That(results[0].GetProperty("status").GetString(), Is.EqualTo("landed"));
            Assert.That(results[0].GetProperty("model").GetString(), Is.EqualTo("fixed-step"), "fixed-step is the default model");
        }

        [Test]
        public void Cli_Help_ListsBothCommandsExitZero()
        {
            CliRun run = CliRun.Of("--help");

            Assert.That(run.ExitCode, Is.EqualTo(0));
            Assert.That(run.Stdout, Does.Contain("predict").And.Contain("draw"));
        }

        static XElement[] Panels(XDocument svg) =>
            svg.Descendants(s_Svg + "g").Where(g => (string)g.Attribute("class") == "panel").ToArray();
    }
}
