using System;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Xml.Linq;
using NUnit.Framework;

namespace Touchdown.Cli.Tests
{
    /// <summary>
    /// The <c>legs</c> command: it runs, writes its file, and draws the feet where an independent computation puts them:
    /// the fixed-step contact from <see cref="Kinematics"/>, then the sample rig's stance (0.3 m) and ankle height (0.08 m).
    /// </summary>
    public sealed class LegsCommandTests
    {
        const double k_HalfStance = 0.15;  // half of LandingLegRig's default stance width, 0.3 m
        const double k_AnkleHeight = 0.08; // the sample rig's ankle height above the sole
        const double k_Tolerance = 2e-4;   // world units: float rounding of a 3 m flight

        static readonly XNamespace s_Svg = "http://www.w3.org/2000/svg";

        // A 0.5 × 1.6 m capsule thrown sideways from 2 m over flat ground, as the sample's character is shaped.
        const string k_FlatScene = @"{""scenarios"": [{
  ""name"": ""flat capsule"",
  ""gravity"": [0, -9.81],
  ""fixedDeltaTime"": 0.02,
  ""body"": {""position"": [0, 2], ""velocity"": [3, 0], ""shape"": {""type"": ""capsule"", ""size"": [0.5, 1.6]}},
  ""terrain"": [{""type"": ""edge-chain"", ""points"": [[-5, 0], [20, 0]]}],
  ""predictor"": {""timeStep"": 0.02, ""maxSteps"": 500}
}]}";

        [Test]
        public void Legs_NoArguments_DrawsTheThreeBuiltInScenes()
        {
            CliRun run = CliRun.Of("legs");

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            XDocument svg = XDocument.Parse(run.Stdout);
            Assert.That(Panels(svg), Has.Length.EqualTo(3));
            string[] texts = svg.Descendants(s_Svg + "text").Select(e => e.Value).ToArray();
            Assert.That(texts, Has.Member("flat ground").And.Member("20\u00b0 slope").And.Member("step edge"));
        }

        [Test]
        public void Legs_SvgOutput_FileWrittenAndReported()
        {
            string output = TempFiles.NewPath(".svg");

            CliRun run = CliRun.Of("legs", "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            Assert.That(File.Exists(output), Is.True);
            Assert.That(run.Stdout, Does.Contain(output + ": drew 3 scenarios"));
            Assert.That(XDocument.Load(output).Root.Name, Is.EqualTo(s_Svg + "svg"));
        }

        [Test]
        public void Legs_PngOutput_PictureOfTheSvg()
        {
            string output = TempFiles.NewPath(".png");

            CliRun run = CliRun.Of("legs", "--out", output);

            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            PngCheck.MatchesSvg(output, CliRun.Of("legs").Stdout);
        }

        [Test]
        public void Legs_FlatGroundCapsule_FeetHalfAStanceEitherSideOfTheClosedFormContact()
        {
            Kinematics.Contact contact = Kinematics.FixedStep(FlatFlight());

            XDocument svg = XDocument.Parse(Run(k_FlatScene).Stdout);

            // Travelling toward +X, the front foot is the one ahead of the contact.
            AssertAt(Marker(svg, "foot-target", "front"), contact.X + k_HalfStance, 0.0, "front foot");
            AssertAt(Marker(svg, "foot-target", "back"), contact.X - k_HalfStance, 0.0, "back foot");
        }

        [Test]
        public void Legs_FlatGroundCapsule_AnklesPlantedAnkleHeightAboveTheFeet()
        {
            Kinematics.Contact contact = Kinematics.FixedStep(FlatFlight());

            XDocument svg = XDocument.Parse(Run(k_FlatScene).Stdout);

            // At touchdown the weight is 1 and both targets are within reach, so the IK puts each ankle on its target.
            AssertAt(Marker(svg, "ankle", "front"), contact.X + k_HalfStance, k_AnkleHeight, "front ankle");
            AssertAt(Marker(svg, "ankle", "back"), contact.X - k_HalfStance, k_AnkleHeight, "back ankle");
        }

        [Test]
        public void Legs_StepEdgeScene_EachFootOnTheGroundUnderIt()
        {
            XDocument svg = XDocument.Parse(CliRun.Of("legs").Stdout);
            XElement panel = Panels(svg)[2]; // step edge: ledge y = 0.15 left of x = 1.2, ground y = 0 right of it

            foreach (string leg in new[] { "front", "back" })
            {
                XElement foot = panel.Descendants(s_Svg + "circle").Single(e => (string)e.Attribute("class") == "foot-target" && (string)e.Attribute("data-leg") == leg);
                double x = Number(foot, "data-x"), y = Number(foot, "data-y");
                Assert.That(y, Is.EqualTo(x < 1.2 ? 0.15 : 0.0).Within(1e-5), leg + " foot at x = " + x);
            }
            double front = Number(panel.Descendants(s_Svg + "circle").Single(e => (string)e.Attribute("class") == "foot-target"
                && (string)e.Attribute("data-leg") == "front"), "data-x");
            Assert.That(front, Is.GreaterThan(1.2), "the front foot reaches past the edge, for the lower ground");
        }

        [Test]
        public void Legs_BuiltInScenes_EveryFootReachesItsTargetAtTouchdown()
        {
            // The built-in scenes illustrate the rig planting both feet; a leg sent beyond its reach is drawn with an
            // "out of reach" mark, which none of them may need.
            string svg = CliRun.Of("legs").Stdout;
            Assert.That(svg, Does.Not.Contain("out of reach"));
        }

        [Test]
        public void Legs_ThreeFramesBefore_WeightsFollowTheSmoothstep()
        {
            XDocument svg = XDocument.Parse(CliRun.Of("legs", "--frames", "3").Stdout);
            string[] texts = Panels(svg)[0].Descendants(s_Svg + "text").Select(e => e.Value).ToArray();

            // Moments 0.25, 0.1667 and 0.0833 s before touchdown over a 0.25 s lead: x = 1 − t/lead, w = 3x² − 2x³.
            foreach (double before in new[] { 0.25, 0.25 * 2 / 3, 0.25 / 3 })
            {
                double x = 1 - before / 0.25, w = 3 * x * x - 2 * x * x * x;
                string label = "\u2212" + before.ToString("F2", CultureInfo.InvariantCulture) + " s, w " + w.ToString("F2", CultureInfo.InvariantCulture);
                Assert.That(texts, Has.Member(label));
            }
            Assert.That(Panels(svg)[0].Descendants(s_Svg + "g").Count(g => ((string)g.Attribute("class") ?? "").StartsWith("frame", StringComparison.Ordinal)),
                Is.EqualTo(4), "three moments before touchdown and touchdown itself");
        }

        [TestCase("9")]
        [TestCase("-1")]
        [TestCase("two")]
        public void Legs_BadFrames_ExitTwoNamingTheOption(string frames)
        {
            CliRun run = CliRun.Of("legs", "--frames", frames);

            Assert.That(run.ExitCode, Is.EqualTo(2));
            Assert.That(run.ErrorLines, Has.Length.EqualTo(1));
            Assert.That(run.ErrorLines[0], Does.StartWith("--frames: "));
        }

        static Flight FlatFlight() => new Flight
        {
            Name = "flat capsule", X0 = 0, Y0 = 2, Vx = 3, Vy = 0, Gx = 0, Gy = -9.81, Nx = 0, Ny = 1, C = 0, Reach = 0.8,
            FixedDeltaTime = 0.02, ContactOffset = 0.01,
        };

        static CliRun Run(string json)
        {
            CliRun run = CliRun.Of("legs", TempFiles.Write(json));
            Assert.That(run.ExitCode, Is.EqualTo(0), run.Stderr);
            return run;
        }

        static XElement Marker(XDocument svg, string kind, string leg) =>
            svg.Descendants(s_Svg + "circle").Single(e => (string)e.Attribute("class") == kind && (string)e.Attribute("data-leg") == leg);

        static void AssertAt(XElement marker, double x, double y, string what)
        {
            Assert.That(Number(marker, "data-x"), Is.EqualTo(x).Within(k_Tolerance), what + " x");
            Assert.That(Number(marker, "data-y"), Is.EqualTo(y).Within(k_Tolerance), what + " y");
        }

        static double Number(XElement e, string attribute) => double.Parse((string)e.Attribute(attribute), CultureInfo.InvariantCulture);

        static XElement[] Panels(XDocument svg) =>
            svg.Descendants(s_Svg + "g").Where(g => (string)g.Attribute("class") == "panel").ToArray();
    }
}
